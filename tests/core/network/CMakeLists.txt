# tests for core/network
