# tests for core/world
