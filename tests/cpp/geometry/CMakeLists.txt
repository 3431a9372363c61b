# Tests of the geometry layer (Workspace, Roadmap, CostMatrixBuilder); they
# link missionplan_geometry, which brings OMPL and FCL.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB MISSIONPLAN_GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${MISSIONPLAN_GEOMETRY_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(geometry_${name} ${src})
  target_link_libraries(geometry_${name} PRIVATE missionplan_geometry GTest::gtest GTest::gtest_main)
  missionplan_warnings(geometry_${name})
  gtest_discover_tests(geometry_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
