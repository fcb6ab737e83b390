# tests for core/evolution
