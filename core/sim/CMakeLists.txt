target_sources(arbib-core PRIVATE
  Behaviour.cpp Behaviour.h
  NetworkController.cpp NetworkController.h
  Simulation.cpp Simulation.h
  TraceIO.cpp TraceIO.h
)
