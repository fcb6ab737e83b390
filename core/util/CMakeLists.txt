target_sources(arbib-core PRIVATE
  AtomicFile.cpp AtomicFile.h
  InputError.h
  JsonReader.cpp JsonReader.h
  Rng.h
)
