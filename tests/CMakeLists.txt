# deal.II-style tests: NAME.cc or NAME.prm with NAME.output (and NAME.mpirun=N.output).
# .cc tests link libmeshfrac; .prm tests run through meshfrac-test-driver, which
# runs meshfrac in-process and writes the checked quantities to "output".
set(TEST_LIBRARIES meshfrac_library)
set(TEST_TARGET meshfrac-test-driver)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
add_executable(meshfrac-test-driver ${CMAKE_CURRENT_SOURCE_DIR}/driver/meshfrac_test_driver.cc)
target_link_libraries(meshfrac-test-driver meshfrac_library)
deal_ii_setup_target(meshfrac-test-driver)
# The precompiled header that the tests' executables reuse (the same flags
# and definitions but the tests' own SOURCE_DIR, which no header reads; the
# library's has meshfrac_library_EXPORTS).
target_precompile_headers(meshfrac-test-driver PRIVATE ${MESHFRAC_PRECOMPILED_HEADERS})
add_compile_definitions(MESHFRAC_BINARY_DIR="${CMAKE_BINARY_DIR}"
                        MESHFRAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The tests of one folder: deal.II's pickup (NAME.cc or NAME.prm with
# NAME.output and NAME.mpirun=N.output), then the properties every test
# needs. Called by the CMakeLists.txt of each folder.
macro(meshfrac_pickup_tests)
  deal_ii_pickup_tests()
  # The tests' executables reuse the test driver's precompiled header: a
  # test compiles in about half the time.
  get_property(_meshfrac_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_target ${_meshfrac_targets})
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "EXECUTABLE")
      target_precompile_headers(${_target} REUSE_FROM meshfrac-test-driver)
    endif()
  endforeach()
  get_property(_meshfrac_tests DIRECTORY PROPERTY TESTS)
  if(_meshfrac_tests)
    # OpenMPI refuses to run as root (CI containers) unless told; harmless
    # otherwise.
    set_tests_properties(${_meshfrac_tests} PROPERTIES
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
    # NAME and NAME.mpirun=2 build the same executable: under ctest -j they
    # must not run (and build) at the same time. deal.II only chains the
    # mpirun variants among themselves, not with the plain one.
    foreach(_test ${_meshfrac_tests})
      string(REGEX REPLACE "\\.mpirun=[0-9]+" "" _executable "${_test}")
      set_tests_properties(${_test} PROPERTIES RESOURCE_LOCK "${_executable}")
      # deal.II's run step of a NAME.prm test depends on the driver only, so
      # an edited parameter file (its "# check:" lines) would not rerun the
      # test: make the run depend on the file too.
      if(_test MATCHES "^[^/]+/([^.]+)(\\.mpirun=([0-9]+))?\\.([a-z]+)$")
        set(_name "${CMAKE_MATCH_1}")
        set(_directory "${CMAKE_CURRENT_BINARY_DIR}/${_name}.${CMAKE_MATCH_4}")
        if(CMAKE_MATCH_3)
          string(APPEND _directory "/mpirun=${CMAKE_MATCH_3}")
        endif()
        if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.prm")
          add_custom_command(OUTPUT "${_directory}/output" APPEND
            DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.prm")
        endif()
      endif()
    endforeach()
  endif()
endmacro()

# One folder per subsystem, as the library's (doc/architecture.md), and the
# scripts' tests.
foreach(_folder geometry efg material loading fracture time_integration
                efg_solid shell application scripts)
  add_subdirectory(${_folder})
endforeach()
