# fcv_add_gate(NAME name CONFIG gate.toml [PLUGINS target...] [ARGS arg...] [WORKING_DIRECTORY dir])
# A ctest test running `fcv gate CONFIG --junit <build>/NAME-junit.xml ARGS` (docs/gate.md §CMake). Each plugin
# target's file is passed to the config through the environment: FCV_PLUGIN_<TARGET> (upper case, '-' → '_'),
# and FCV_PLUGIN when there is one; a gate config writes plugin = "${FCV_PLUGIN}". The test fails when the gate
# fails (exit 1) or cannot run (exit 2).
function(fcv_add_gate)
  cmake_parse_arguments(G "" "NAME;CONFIG;WORKING_DIRECTORY" "PLUGINS;ARGS" ${ARGN})
  if(NOT G_NAME OR NOT G_CONFIG)
    message(FATAL_ERROR "fcv_add_gate: NAME and CONFIG are required")
  endif()
  get_filename_component(_config "${G_CONFIG}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT G_WORKING_DIRECTORY)
    get_filename_component(G_WORKING_DIRECTORY "${_config}" DIRECTORY)
  endif()
  set(_env "")
  foreach(t IN LISTS G_PLUGINS)
    string(TOUPPER "${t}" _up)
    string(REPLACE "-" "_" _up "${_up}")
    list(APPEND _env "FCV_PLUGIN_${_up}=$<TARGET_FILE:${t}>")
  endforeach()
  list(LENGTH G_PLUGINS _n)
  if(_n EQUAL 1)
    list(APPEND _env "FCV_PLUGIN=$<TARGET_FILE:${G_PLUGINS}>")
  endif()
  add_test(NAME ${G_NAME}
           COMMAND fcv::fcv gate "${_config}" --junit "${CMAKE_CURRENT_BINARY_DIR}/${G_NAME}-junit.xml" --quiet
                   ${G_ARGS}
           WORKING_DIRECTORY "${G_WORKING_DIRECTORY}")
  if(_env)
    set_tests_properties(${G_NAME} PROPERTIES ENVIRONMENT "${_env}")
  endif()
endfunction()
