# tests for core/khepera
