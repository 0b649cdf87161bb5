# benchmarks are added per layer
