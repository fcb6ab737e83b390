# tests for core/util
