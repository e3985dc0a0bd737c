# Every tests/<module>/**/<name>_test.cpp becomes one GoogleTest executable, registered with ctest
# and labelled with its module. tests/support/ holds what several tests share.
include(GoogleTest)
add_library(gwsweep_test_support INTERFACE)
gwsweep_expose_headers(gwsweep_test_support tests)

function(gwsweep_add_test_dir dir)
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} gwsweep_test_support gwsweep_oracles
      GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      GWSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      GWSWEEP_BINARY="$<TARGET_FILE:gwsweep>")
    # Tests that run the program end to end need it built first.
    if(dir STREQUAL "cli" OR dir STREQUAL "jobs" OR dir STREQUAL "viz")
      add_dependencies(${name} gwsweep)
    endif()
    # Programs that open pages in headless Chromium (tests/support/browser_check.hpp) are
    # labelled <module>_browser, which both -L <module> and -L browser match (labels are regular
    # expressions; a second label does not survive test discovery's property list).
    set(label ${dir})
    if(name MATCHES "_browser_test$")
      set(label ${dir}_browser)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
    list(APPEND dir_tests ${name})
  endforeach()
  # gwsweep_tests_<dir>: builds this module's tests only (the SSE2 pass of scripts/test.sh
  # builds and runs just the kernels' tests).
  add_custom_target(gwsweep_tests_${dir})
  if(dir_tests)
    add_dependencies(gwsweep_tests_${dir} ${dir_tests})
  endif()
endfunction()

gwsweep_add_test_dir(io gwsweep_io)
gwsweep_add_test_dir(parallel gwsweep_parallel OpenMP::OpenMP_CXX)
gwsweep_add_test_dir(kernels gwsweep_kernels)
gwsweep_add_test_dir(engine gwsweep_engine)
gwsweep_add_test_dir(table gwsweep_table)
gwsweep_add_test_dir(parquet gwsweep_parquet)
gwsweep_add_test_dir(stats gwsweep_stats)
gwsweep_add_test_dir(jobs gwsweep_jobs gwsweep_parquet gwsweep_io)
gwsweep_add_test_dir(cli gwsweep_engine gwsweep_parquet gwsweep_io gwsweep_jobs)
gwsweep_add_test_dir(viz gwsweep_viz)

# `gwsweep run` under mpirun: only in an MPI build (-DGWSWEEP_MPI=ON; scripts/test.sh builds one).
if(GWSWEEP_MPI)
  add_test(NAME MpiRun.RanksGiveTheSingleRunAndAKilledRankResumes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_run_test.sh $<TARGET_FILE:gwsweep>
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(MpiRun.RanksGiveTheSingleRunAndAKilledRankResumes PROPERTIES LABELS mpi)
endif()
