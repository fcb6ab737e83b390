target_sources(arbib-core PRIVATE
  Pruning.cpp Pruning.h
  Reproduction.cpp Reproduction.h
)
