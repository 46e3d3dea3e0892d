cmake_minimum_required(VERSION 3.13.4)

# deal.II's macro would default to a Debug build; TopoFEM defaults to Release.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()
project(TopoFEM LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

foreach(feature TRILINOS P4EST GMSH MPI)
  if(NOT DEAL_II_WITH_${feature})
    message(FATAL_ERROR "TopoFEM needs deal.II configured with ${feature}")
  endif()
endforeach()

find_package(CGAL 5.5 REQUIRED)
find_package(VTK 9 COMPONENTS IOXML CommonCore CommonDataModel REQUIRED)
# TopoSPAM's vertex-model frames are JSON (Debian: nlohmann-json3-dev, installed by scripts/setup).
find_package(nlohmann_json 3 REQUIRED)

# One shared library per area; parts register themselves at load time, so the
# executable links every area whether or not it calls into it directly.
function(topofem_area_library name)
  set(sources "")
  foreach(area ${ARGN})
    file(GLOB_RECURSE area_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/${area}/*.cc)
    list(APPEND sources ${area_sources})
  endforeach()
  set(target topofem_${name})
  add_library(${target} SHARED ${sources})
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_compile_definitions(${target} PUBLIC TOPOFEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  deal_ii_setup_target(${target})
  set(TOPOFEM_AREA_LIBRARIES ${TOPOFEM_AREA_LIBRARIES} ${target} PARENT_SCOPE)
endfunction()

# Developers may build a subset, e.g. -DTOPOFEM_LIBRARIES="core;vertex_model".
set(TOPOFEM_LIBRARIES "core;fem;vertex_model;spring_lattice" CACHE STRING
    "Which area libraries to build (core is always built)")

set(TOPOFEM_AREA_LIBRARIES "")
topofem_area_library(core core)
if("fem" IN_LIST TOPOFEM_LIBRARIES)
  # Finite-element areas: meshes, shared FE tools, the Stokes core (and the fluids built on it).
  topofem_area_library(fem mesh fem stokes)
  find_library(GMSH_LIBRARY gmsh REQUIRED)
  target_link_libraries(topofem_fem topofem_core ${GMSH_LIBRARY})
endif()
if("fem" IN_LIST TOPOFEM_LIBRARIES)
  # Comparison against meshfree (TopoSPAM/OpenFPM) results: readers, FEM point
  # evaluation, scattered-data interpolation. It does not link the active fluid
  # (models are found through the registry), so the active fluid can use it.
  topofem_area_library(compare compare)
  target_link_libraries(topofem_compare topofem_fem VTK::IOXML VTK::CommonCore VTK::CommonDataModel
                        nlohmann_json::nlohmann_json)
  # The active polar fluid, on the Stokes core; its initial polarity may be
  # read from a TopoFEM output or meshfree data (the compare area's readers).
  topofem_area_library(active_fluid active_fluid)
  target_link_libraries(topofem_active_fluid topofem_fem topofem_compare)
  # The active nematic shares the anchoring kinds of the active fluid.
  topofem_area_library(active_nematic active_nematic)
  target_link_libraries(topofem_active_nematic topofem_fem topofem_active_fluid)
endif()
foreach(area vertex_model spring_lattice)
  if("${area}" IN_LIST TOPOFEM_LIBRARIES AND EXISTS ${CMAKE_SOURCE_DIR}/source/${area})
    topofem_area_library(${area} ${area})
    target_link_libraries(topofem_${area} topofem_core CGAL::CGAL)
  endif()
endforeach()

add_executable(topofem source/app/main.cc)
deal_ii_setup_target(topofem)
# --no-as-needed for the whole link line: CMake reorders libraries after their
# dependents, so a flag pair around the list would not cover all of them.
target_link_options(topofem PRIVATE "LINKER:--no-as-needed")
target_link_libraries(topofem ${TOPOFEM_AREA_LIBRARIES})
set_target_properties(topofem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
