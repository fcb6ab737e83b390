target_sources(arbib-core PRIVATE
  BuiltinWorlds.cpp BuiltinWorlds.h
  MichelWorld.cpp MichelWorld.h
  RectGeometry.cpp RectGeometry.h
  World.cpp World.h
  WorldJson.cpp WorldJson.h
)
