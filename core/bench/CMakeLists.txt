target_sources(arbib-core PRIVATE
  BenchWorkloads.cpp BenchWorkloads.h
)
