cmake_minimum_required(VERSION 3.22)
project(fcv VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# `pip wheel . -C cmake.define.FCV_WHEEL_FROM_BUILD=DIR` (scripts/build_wheel.sh): the wheel packs the module and the
# executable that the build in DIR made from these sources, instead of compiling everything a second time.
if(SKBUILD AND FCV_WHEEL_FROM_BUILD)
  file(GLOB _core_so "${FCV_WHEEL_FROM_BUILD}/python/fcv/_core*.so")
  if(NOT _core_so OR NOT EXISTS "${FCV_WHEEL_FROM_BUILD}/fcv")
    message(FATAL_ERROR "FCV_WHEEL_FROM_BUILD=${FCV_WHEEL_FROM_BUILD}: no python/fcv/_core*.so or fcv there (build first)")
  endif()
  install(FILES ${_core_so} "${FCV_WHEEL_FROM_BUILD}/python/fcv/_core.pyi" DESTINATION fcv COMPONENT python)
  install(PROGRAMS "${FCV_WHEEL_FROM_BUILD}/fcv" DESTINATION "${SKBUILD_SCRIPTS_DIR}" COMPONENT python)
  foreach(t _core _core_stub fcv)  # the targets pyproject.toml names: built already
    add_custom_target(${t})
  endforeach()
  return()
endif()

# The Python module (python/module.cpp) links the static libraries below into a shared object: they are compiled
# position-independent (without semantic interposition, so calls inside a library still inline as in an executable).
option(FCV_PYTHON_MODULE "Build the Python module fcv._core (nanobind; docs/python.md)" ON)
if(FCV_PYTHON_MODULE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# No -ffast-math anywhere. Every translation unit is compiled without FP contraction; the one FMA variant
# (float/naive_fma.cpp) turns contraction on for itself alone.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)

# Before CGAL: CGAL's package configuration would otherwise default BUILD_TESTING to OFF.
include(CTest)
find_package(CGAL REQUIRED)
find_library(GMP_LIB gmp REQUIRED)
find_library(GMPXX_LIB gmpxx REQUIRED)
find_path(GMP_INCLUDE gmpxx.h REQUIRED)

set(FCV_PYTHON "${CMAKE_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH "Python with the scripts' requirements")

# The rooms of the house (docs/architecture.md), bottom to top; each library links only the rooms below it, and
# tests/python/test_layout.py checks every #include against the same order.
find_library(QHULL_R_LIB qhull_r REQUIRED)
find_library(MPFR_LIB mpfr REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)

# support/: the one clock, the one parallel loop (oneTBB) and the memory limit. Depends on nothing of ours.
add_library(fcv_support STATIC support/parallel.cpp support/memory.cpp)
target_include_directories(fcv_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fcv_support PUBLIC TBB::tbb Threads::Threads)

# model/: contacts, wrenches, quadruple ranks, the method descriptor, file I/O, exact conversions.
add_library(fcv_model STATIC model/contacts_io.cpp model/method.cpp model/off_mesh.cpp model/quad_list_io.cpp)
target_link_libraries(fcv_model PUBLIC fcv_support ${GMPXX_LIB} ${GMP_LIB})

# algo/: the papers' algorithms as templates on the scalar, and the FINDINTS machinery (range tree, box masks,
# vector kernels).
add_library(fcv_algo STATIC algo/simd.cpp algo/box_masks_avx2.cpp algo/box_masks_avx512.cpp algo/findints_simd.cpp
            algo/findints_simd512.cpp algo/angle.cpp)
target_link_libraries(fcv_algo PUBLIC fcv_model)
# The FINDINTS vector kernels and box masks: AVX2 / AVX-512 instructions (chosen at run time). Contraction stays
# off there as everywhere, so no FMA is emitted (ctest no_fma_outside_naive_fma checks the object code).
set_source_files_properties(algo/findints_simd.cpp algo/box_masks_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
set_source_files_properties(algo/findints_simd512.cpp algo/box_masks_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")

# float/: faithful float instantiations, one file per method.
add_library(fcv_float STATIC float/naive.cpp float/naive_corrected.cpp float/naive_ld.cpp float/naive_fma.cpp
            float/findints.cpp float/findints_corrected.cpp float/qd.cpp float/nsc_filter.cpp float/nsc_filter_mpfr.cpp float/naive_mpfr.cpp
            float/ponce_lemma1.cpp float/ponce_theta_span.cpp float/ponce_concurrent.cpp float/ponce_prop1.cpp
            float/ponce_projection.cpp)
target_link_libraries(fcv_float PUBLIC fcv_algo CGAL::CGAL ${MPFR_LIB})
set_source_files_properties(float/naive_fma.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-mfma")

# exact/: the same algorithms evaluated exactly, and the exact deciders (never float/).
add_library(fcv_exact STATIC exact/planar_fc_gmp.cpp exact/planar_fc_memo.cpp exact/pencils.cpp exact/findints_exact.cpp
            exact/planar_boundary.cpp exact/naive_exactly.cpp exact/qd_exactly.cpp exact/facet_rule_exactly.cpp
            exact/nsc_filter_exact.cpp exact/isolated_worker.cpp
            exact/ponce_lemma1_exactly.cpp exact/ponce_theta_span_exactly.cpp exact/ponce_concurrent_exactly.cpp
            exact/ponce_prop1_exactly.cpp exact/ponce_projection_exactly.cpp
            exact/ponce_lp_filtered.cpp exact/ponce_lp_qsopt.cpp exact/ponce_irredundant.cpp)
find_library(GLPK_LIB glpk REQUIRED)
find_library(QSOPT_EX_LIB qsopt_ex REQUIRED)  # Debian's libqsopt-ex-dev: the regions' exact LP
target_link_libraries(fcv_exact PUBLIC fcv_algo CGAL::CGAL ${MPFR_LIB} ${GLPK_LIB} ${QSOPT_EX_LIB})

# oracle/: independent ground truth (model/, support/ and CGAL only).
add_library(fcv_oracle STATIC oracle/quickhull.cpp oracle/positive_span_lp.cpp oracle/complete.cpp
            oracle/complete_linalg.cpp oracle/complete_barrier_53.cpp oracle/complete_barrier_113.cpp
            oracle/complete_barrier_256.cpp oracle/theta_span_oracle.cpp oracle/projection_cdd.cpp oracle/projection_ppl.cpp)
find_library(CDDGMP_LIB cddgmp REQUIRED)
find_library(PPL_LIB ppl REQUIRED)
target_link_libraries(fcv_oracle PUBLIC fcv_model CGAL::CGAL Eigen3::Eigen ${MPFR_LIB} ${CDDGMP_LIB} ${PPL_LIB})
# PPL 1.2's headers predate C++20 (std::iterator, ...): its one translation unit is compiled as C++17, warnings off.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # PPL's headers need GCC (missing `typename`s); the clang build (fuzz/build.sh) has the PPL oracle unavailable.
  set_source_files_properties(oracle/projection_ppl.cpp PROPERTIES COMPILE_DEFINITIONS FCV_NO_PPL)
else()
  set_source_files_properties(oracle/projection_ppl.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17;-w")
endif()

# peers/: what other libraries do (qhull as GraspIt!/OpenRAVE/Simox call it, scipy and cvxpy through Python, the
# linearized friction cones).
add_library(fcv_peers STATIC peers/qhull_peer.cpp peers/qhull_graspit.cpp peers/qhull_openrave.cpp
            peers/qhull_simox.cpp peers/qhull6_8.cpp peers/linearized.cpp peers/scipy_hull.cpp peers/socp.cpp
            peers/python_peer.cpp peers/external_method.cpp peers/plugin.cpp peers/subprocess.cpp
            peers/ponce_concurrent_glpk.cpp)
target_link_libraries(fcv_peers PUBLIC fcv_float fcv_exact fcv_oracle ${QHULL_R_LIB} ${GLPK_LIB} ${CMAKE_DL_LIBS})
# include/: the installed headers of external methods (fcv/predicate.h, fcv/client.hpp)
target_include_directories(fcv_peers PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(fcv_peers PRIVATE FCV_DEFAULT_PYTHON="${FCV_PYTHON}"
                           FCV_DEFAULT_SCRIPTS="${CMAKE_SOURCE_DIR}/scripts"
                           FCV_DEFAULT_PYTHON_PACKAGE="${CMAKE_SOURCE_DIR}/python")

# The embedded corpus: corpus/2d, corpus/2d-exact and 3d-exact (with unit/), corpus/regressions and corpus/3d compiled into the binary, so `fcv report` runs
# anywhere.
file(GLOB FCV_CORPUS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/corpus/2d/*.contacts)
list(SORT FCV_CORPUS_FILES)
file(GLOB FCV_CORPUS_EXACT_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/corpus/2d-exact/*.contacts
     ${CMAKE_SOURCE_DIR}/corpus/2d-exact/unit/*.contacts ${CMAKE_SOURCE_DIR}/corpus/3d-exact/*.contacts
     ${CMAKE_SOURCE_DIR}/corpus/3d-exact/unit/*.contacts)
list(SORT FCV_CORPUS_EXACT_FILES)
file(GLOB FCV_REGRESSION_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/corpus/regressions/*.contacts)
list(SORT FCV_REGRESSION_FILES)
file(GLOB FCV_CORPUS3D_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/corpus/3d/*.contacts ${CMAKE_SOURCE_DIR}/corpus/3d/meshes/*.off)
list(SORT FCV_CORPUS3D_FILES)
set(_emb "// generated by CMake from corpus/2d, 2d-exact, 3d-exact, regressions and 3d — do not edit\n#include \"harness/embedded_corpus.hpp\"\nnamespace fcv {\nnamespace {\n")
set(_tab "")
set(_i 0)
# a corpus file's content, not only its name, is part of the configuration: editing one re-embeds it
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${FCV_CORPUS_FILES} ${FCV_CORPUS_EXACT_FILES} ${FCV_REGRESSION_FILES} ${FCV_CORPUS3D_FILES})
foreach(f ${FCV_CORPUS_FILES} ${FCV_CORPUS_EXACT_FILES} ${FCV_REGRESSION_FILES} ${FCV_CORPUS3D_FILES})
  file(READ ${f} _hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _hex "${_hex}")
  file(RELATIVE_PATH _name ${CMAKE_SOURCE_DIR} ${f})
  string(APPEND _emb "const char d${_i}[] = {${_hex}0};\n")
  string(APPEND _tab "  {\"${_name}\", d${_i}, sizeof(d${_i}) - 1},\n")
  math(EXPR _i "${_i}+1")
endforeach()
string(APPEND _emb "}  // namespace\nconst std::vector<EmbeddedFile>& embedded_corpus() {\n  static const std::vector<EmbeddedFile> v = {\n${_tab}  };\n  return v;\n}\n}  // namespace fcv\n")
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_corpus.cpp CONTENT "${_emb}")

# harness/: the registry, the one comparison, fault classification, JSON, the embedded corpus.
add_library(fcv_harness STATIC harness/registry.cpp harness/compare.cpp harness/compare_render.cpp
            harness/queries.cpp harness/geometry_reference.cpp harness/oracle_check.cpp harness/progress.cpp
            harness/embedded_corpus.cpp harness/external.cpp harness/verdicts_file.cpp harness/regions.cpp harness/compare_partial.cpp harness/shard_documents.cpp harness/enumerate.cpp
            ${CMAKE_BINARY_DIR}/generated/embedded_corpus.cpp)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(fcv_harness PUBLIC fcv_peers nlohmann_json::nlohmann_json)

# fuzz/: degeneracy generators, the fcv fuzz campaign, the shrinker (libFuzzer targets: fuzz/build.sh).
add_library(fcv_fuzzlib STATIC fuzz/generators.cpp fuzz/generators3d.cpp fuzz/campaign.cpp fuzz/fuzz_partial.cpp
            fuzz/shrink.cpp)
target_link_libraries(fcv_fuzzlib PUBLIC fcv_harness)

# report/: the default campaign, computed into a result and rendered (above fuzz/: it includes a fuzzing section).
# The prose of the report: report/templates/report.md.in, embedded like the corpus.
file(READ ${CMAKE_SOURCE_DIR}/report/templates/report.md.in _tmpl HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _tmpl "${_tmpl}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/report/templates/report.md.in)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/report_template.cpp CONTENT
     "// generated by CMake from report/templates/report.md.in — do not edit\nnamespace fcv::report {\nnamespace {\nconst unsigned char d[] = {${_tmpl}0};\n}  // namespace\nextern const char* const kReportTemplate;\nconst char* const kReportTemplate = reinterpret_cast<const char*>(d);\n}  // namespace fcv::report\n")
# GCC 12 reports -Wrestrict on "literal" + std::string chains that are correct (GCC bug 105329).
add_library(fcv_report STATIC report/report.cpp report/compute.cpp report/compute3d.cpp report/render_markdown.cpp
            report/render_markdown3d.cpp report/render_exact_geometry.cpp report/render_json.cpp report/template.cpp report/extras.cpp report/plots.cpp report/ponce.cpp report/tiers.cpp report/shards.cpp
            ${CMAKE_BINARY_DIR}/generated/report_template.cpp)
target_compile_options(fcv_report PRIVATE -Wno-restrict)
target_link_libraries(fcv_report PUBLIC fcv_fuzzlib)

# libFuzzer targets (fuzz/build.sh configures a separate clang build with sanitizers and turns this on).
option(FCV_FUZZ_TARGETS "Build the libFuzzer targets" OFF)
set(FCV_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING "link flags of the fuzzing engine (OSS-Fuzz: LIB_FUZZING_ENGINE)")
if(FCV_FUZZ_TARGETS)
  separate_arguments(_engine UNIX_COMMAND "${FCV_FUZZ_ENGINE}")
  foreach(t fuzz_contacts_parser fuzz_planar_differential fuzz_planar_batch fuzz_spatial_differential)
    add_executable(${t} fuzz/${t}.cpp)
    target_link_libraries(${t} PRIVATE fcv_fuzzlib)
    target_link_options(${t} PRIVATE ${_engine})
  endforeach()
endif()

# gate/: the CI gate (above report/: its pictures share the report's plotting script).
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(fcv_gate STATIC gate/config.cpp gate/gate.cpp gate/outputs.cpp)
target_link_libraries(fcv_gate PUBLIC fcv_report nlohmann_json::nlohmann_json PkgConfig::TOMLPP)

add_executable(fcv cli/fcv.cpp cli/cmd_compare.cpp cli/cmd_enumerate.cpp cli/cmd_report.cpp cli/cmd_fuzz.cpp
               cli/cmd_campaign.cpp cli/cmd_decode.cpp cli/cmd_gate.cpp cli/cmd_import.cpp cli/cmd_regions.cpp)
target_link_libraries(fcv PRIVATE fcv_gate CLI11::CLI11)

# python/: the module fcv._core (nanobind) beside the package's Python files in build/python, so PYTHONPATH=build/python
# imports the package of this build (docs/python.md §Module); `pip install .` builds the same through scikit-build-core
# (pyproject.toml), and its wheel also carries the fcv executable.
if(FCV_PYTHON_MODULE)
  if(NOT SKBUILD)
    set(Python_EXECUTABLE ${FCV_PYTHON})
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE
                  OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  nanobind_add_module(_core NB_STATIC python/module.cpp)
  target_link_libraries(_core PRIVATE fcv_fuzzlib)
  set(FCV_PYDIR ${CMAKE_BINARY_DIR}/python/fcv)
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FCV_PYDIR})
  file(GLOB _pyfiles CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/fcv/*.py ${CMAKE_SOURCE_DIR}/python/fcv/py.typed)
  foreach(f ${_pyfiles})
    get_filename_component(_n ${f} NAME)
    configure_file(${f} ${FCV_PYDIR}/${_n} COPYONLY)
  endforeach()
  nanobind_add_stub(_core_stub MODULE fcv._core OUTPUT ${FCV_PYDIR}/_core.pyi PYTHON_PATH ${CMAKE_BINARY_DIR}/python
                    DEPENDS _core)
  install(TARGETS _core LIBRARY DESTINATION fcv COMPONENT python)
  install(FILES ${FCV_PYDIR}/_core.pyi DESTINATION fcv COMPONENT python)
  if(SKBUILD)
    install(TARGETS fcv RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR} COMPONENT python)
  endif()
endif()

# The CMake package (docs/gate.md §CMake): find_package(fcv) gives fcv::fcv, fcv::predicate and fcv_add_gate(),
# from an install prefix (cmake --install build --prefix P) or from this build tree (fcv_DIR=build).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
add_library(fcv_predicate INTERFACE)
target_include_directories(fcv_predicate INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(fcv_predicate PROPERTIES EXPORT_NAME predicate)
add_library(fcv::predicate ALIAS fcv_predicate)
add_executable(fcv::fcv ALIAS fcv)
install(TARGETS fcv fcv_predicate EXPORT fcvTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/fcv/predicate.h include/fcv/client.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fcv)
set(FCV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fcv)
install(EXPORT fcvTargets NAMESPACE fcv:: DESTINATION ${FCV_CMAKE_DIR})
configure_package_config_file(cmake/fcvConfig.cmake.in ${CMAKE_BINARY_DIR}/fcvConfig.cmake INSTALL_DESTINATION ${FCV_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fcvConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fcvConfig.cmake ${CMAKE_BINARY_DIR}/fcvConfigVersion.cmake cmake/fcvGate.cmake
        DESTINATION ${FCV_CMAKE_DIR})
export(EXPORT fcvTargets NAMESPACE fcv:: FILE ${CMAKE_BINARY_DIR}/fcvTargets.cmake)
configure_file(cmake/fcvGate.cmake ${CMAKE_BINARY_DIR}/fcvGate.cmake COPYONLY)

# bench/: printed ratios, never asserted.
add_executable(fcv_bench_exact bench/bench_exact_vs_naive.cpp)
target_link_libraries(fcv_bench_exact PRIVATE fcv_harness)
add_executable(fcv_bench_findints bench/bench_findints.cpp)
target_link_libraries(fcv_bench_findints PRIVATE fcv_harness)
add_executable(fcv_bench_complete bench/bench_complete.cpp)
target_link_libraries(fcv_bench_complete PRIVATE fcv_harness)
add_executable(fcv_bench_nsc bench/bench_nsc.cpp)
add_executable(fcv_bench_ponce bench/bench_ponce.cpp)
target_link_libraries(fcv_bench_ponce PRIVATE fcv_harness)
# fcv's naive behind the plugin ABI (tests/python/test_external.py, bench/bench_external.sh), and a C++ subprocess
# client (the reference client include/fcv/client.hpp with the textbook test) for the protocol's throughput.
add_library(fcv_naive_plugin MODULE bench/naive_plugin.cpp)
target_include_directories(fcv_naive_plugin PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/include)
set_target_properties(fcv_naive_plugin PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
add_executable(fcv_external_client bench/external_client.cpp)
target_include_directories(fcv_external_client PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(fcv_bench_nsc PRIVATE fcv_harness)

if(BUILD_TESTING)
  add_subdirectory(tests)
  target_link_libraries(test_fuzz_spatial PRIVATE fcv_fuzzlib)  # the 3D decoders of the libFuzzer target (fuzz/)
  target_link_libraries(test_exact_tier PRIVATE fcv_fuzzlib)    # the whole-set decoders (fuzz/generators.hpp)
  target_link_libraries(test_exact_geometry PRIVATE fcv_fuzzlib)  # the exact-geometry fuzz classes
  target_link_libraries(test_toy_method PRIVATE fcv_report)      # compare, fuzz and the report
endif()
