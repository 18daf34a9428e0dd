"""Benchmark and stress-test drivers for smps-run (standard library, numpy, matplotlib only)."""
