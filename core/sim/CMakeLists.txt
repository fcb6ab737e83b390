target_sources(arbib-core PRIVATE
  Behaviour.cpp Behaviour.h
  Simulation.cpp Simulation.h
  TraceIO.cpp TraceIO.h
)
