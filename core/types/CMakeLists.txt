target_sources(arbib-core PRIVATE
  Pose.h
  SensorFrame.h
  WheelSpeeds.h
)
