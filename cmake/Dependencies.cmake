# Every third-party dependency is found here, once, as an imported target.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3 fftw3f)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
find_package(CLI11 CONFIG REQUIRED)
if(CHOROS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # aubio is the external reference our tempo estimate is checked against (tests/tempo).
  pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
endif()
if(CHOROS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
if(CHOROS_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Multimedia LinguistTools Test)
endif()

# Header-only tinygltf ships without a CMake package on Debian.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h PATHS /usr/include /usr/include/tinygltf REQUIRED)
add_library(choros_tinygltf INTERFACE)
target_include_directories(choros_tinygltf SYSTEM INTERFACE ${TINYGLTF_INCLUDE_DIR})

# choros_add_core_module(NAME SOURCES ... DEPS ...): one static library per core module.
function(choros_add_core_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(choros_${name} STATIC ${ARG_SOURCES})
  add_library(choros::${name} ALIAS choros_${name})
  target_include_directories(choros_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(choros_${name} PUBLIC ${ARG_DEPS} PRIVATE choros_warnings)
endfunction()

# choros_add_test(NAME SOURCES ... DEPS ... [LABEL label] [PROPERTIES ...]): one GoogleTest
# executable, tests discovered by ctest and labelled (default `core`: no display, no external tool).
# Executables labelled core or cli also join the `quick_tests` target that `./test.sh --quick` builds.
function(choros_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL core)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main choros_warnings)
  target_compile_definitions(${name} PRIVATE
    CHOROS_SHARED_DIR="${CHOROS_SHARED_DIR}" CHOROS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CHOROS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL} ${ARG_PROPERTIES})
  if(ARG_LABEL STREQUAL "core" OR ARG_LABEL STREQUAL "cli")
    add_dependencies(quick_tests ${name})
  endif()
endfunction()
