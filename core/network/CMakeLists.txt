target_sources(arbib-core PRIVATE
  CompiledNetwork.cpp CompiledNetwork.h
  MotorDecoder.cpp MotorDecoder.h
  Network.cpp Network.h
  NetworkJson.cpp NetworkJson.h
  NeuronModel.h
  ObjectModelEvaluator.cpp ObjectModelEvaluator.h
  Plasticity.h
  Pruning.cpp Pruning.h
)
