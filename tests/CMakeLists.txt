# Every tests/<layer>/<name>_test.cpp becomes one GoogleTest executable, registered with ctest.
include(GoogleTest)
function(gwsweep_add_test_dir dir)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} gwsweep_oracles GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      GWSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      GWSWEEP_BINARY="$<TARGET_FILE:gwsweep>")
    # Tests that run the program end to end need it built first.
    if(dir STREQUAL "cli" OR dir STREQUAL "jobs")
      add_dependencies(${name} gwsweep)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
  endforeach()
endfunction()

gwsweep_add_test_dir(io gwsweep_io)
gwsweep_add_test_dir(kernels gwsweep_kernels)
gwsweep_add_test_dir(engine gwsweep_engine)
gwsweep_add_test_dir(cli gwsweep_engine)
gwsweep_add_test_dir(jobs gwsweep_jobs gwsweep_engine)
