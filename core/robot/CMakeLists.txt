target_sources(arbib-core PRIVATE
  BoxScale.h
  Khepera.cpp Khepera.h
  ObstacleRaster.cpp ObstacleRaster.h
)
