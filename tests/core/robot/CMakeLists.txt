# tests for core/robot
