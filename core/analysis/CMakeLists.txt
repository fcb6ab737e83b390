target_sources(arbib-core PRIVATE
  BaldwinExperiment.cpp BaldwinExperiment.h
  MannWhitney.cpp MannWhitney.h
  Reproduction.cpp Reproduction.h
)
