# Standalone micro-benchmark: cmake -S benchmarks/stokes/setup_costs -B /tmp/setup_costs && make -C /tmp/setup_costs
cmake_minimum_required(VERSION 3.13)
find_package(deal.II 9.4 REQUIRED)
deal_ii_initialize_cached_variables()
project(stokes_setup_costs CXX)
add_executable(stokes_setup_costs setup_costs.cc)
deal_ii_setup_target(stokes_setup_costs RELEASE)
