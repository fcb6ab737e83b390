# tests for core/sim
