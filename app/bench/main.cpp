// coart-bench — Google Benchmark cases for the engine (`make bench` writes build/bench.json).
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
