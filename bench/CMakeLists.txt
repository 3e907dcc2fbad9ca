# benchmarks (Google Benchmark and the planner scaling table)
