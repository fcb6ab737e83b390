target_sources(arbib-core PRIVATE)
