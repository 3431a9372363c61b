cmake_minimum_required(VERSION 3.25...4.0)
project(missionplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MISSIONPLAN_BUILD_PYTHON "Build the Python extension module" ON)
option(MISSIONPLAN_BUILD_CLI "Build the missionplan-cli binary" ON)
option(MISSIONPLAN_BUILD_TESTS "Build the C++ unit tests" ON)
option(MISSIONPLAN_BUILD_BENCHMARKS "Build the C++ benchmark programs in benchmarks/cpp" OFF)
option(MISSIONPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MISSIONPLAN_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)

# The warnings every target of ours is built with (the libraries, the module,
# the CLI, the tests, the benchmarks); errors with MISSIONPLAN_WERROR.
function(missionplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(MISSIONPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(MISSIONPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# ---------------------------------------------------------------------------
# The core library: mission language, verifier, problem IO, solvers.
# It knows nothing of OMPL or FCL (those belong to cpp/geometry, added later).
file(GLOB MISSIONPLAN_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/common/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/mission/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/problem/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/solve/*.cpp)
add_library(missionplan_core STATIC ${MISSIONPLAN_CORE_SOURCES})
target_include_directories(missionplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_link_libraries(missionplan_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
missionplan_warnings(missionplan_core)
target_compile_definitions(missionplan_core PUBLIC MISSIONPLAN_VERSION="${PROJECT_VERSION}")

# ---------------------------------------------------------------------------
# The geometry layer: Workspace (FCL), Roadmap (OMPL PRM), CostMatrixBuilder.
# The only component that includes OMPL or FCL; the core stays free of them.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
if(NOT TARGET ompl::ompl)
  # OMPL 1.5 defines variables only; wrap them so its headers count as system headers.
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
file(GLOB MISSIONPLAN_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/geometry/*.cpp)
add_library(missionplan_geometry STATIC ${MISSIONPLAN_GEOMETRY_SOURCES})
target_link_libraries(missionplan_geometry PUBLIC missionplan_core PRIVATE ompl::ompl fcl Eigen3::Eigen)
missionplan_warnings(missionplan_geometry)

# ---------------------------------------------------------------------------
if(MISSIONPLAN_BUILD_PYTHON)
  find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB MISSIONPLAN_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  pybind11_add_module(_core ${MISSIONPLAN_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE missionplan_core missionplan_geometry)
  missionplan_warnings(_core)
  install(TARGETS _core LIBRARY DESTINATION missionplan COMPONENT python)
endif()

if(MISSIONPLAN_BUILD_CLI)
  find_package(CLI11 CONFIG REQUIRED)
  file(GLOB MISSIONPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/cli/*.cpp)
  add_executable(missionplan-cli ${MISSIONPLAN_CLI_SOURCES})
  target_link_libraries(missionplan-cli PRIVATE missionplan_core CLI11::CLI11)
  missionplan_warnings(missionplan-cli)
  if(SKBUILD)
    # Into the environment's scripts directory (the venv's bin/), beside `missionplan`.
    install(TARGETS missionplan-cli RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR} COMPONENT python)
  else()
    install(TARGETS missionplan-cli RUNTIME DESTINATION bin)
  endif()
endif()

if(MISSIONPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  add_subdirectory(tests/cpp/geometry)
endif()

if(MISSIONPLAN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks/cpp)
endif()
