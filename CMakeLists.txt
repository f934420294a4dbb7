cmake_minimum_required(VERSION 3.25)
project(ohprl VERSION 0.1.0 DESCRIPTION "Human-in-the-loop RL for robot manipulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OHPRL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OHPRL_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(OHPRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OHPRL_WERROR "Treat compiler warnings as errors" OFF)
option(OHPRL_NATIVE "Tune for this machine's CPU (-march=native); off for portable binaries" OFF)

add_compile_options(-Wall -Wextra)
if(OHPRL_WERROR)
  add_compile_options(-Werror)
endif()
if(OHPRL_NATIVE)
  # AVX2/FMA kernels in Eigen's element-wise passes: the learner step is ~20% faster (issue 4).
  # GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on _mm512_undefined_ps (GCC bug 105593,
  # fixed in 13); the portable and sanitizer builds keep the warning.
  add_compile_options(-march=native -Wno-maybe-uninitialized)
endif()
if(OHPRL_SANITIZE)
  # -O1 keeps the sanitized tests fast enough; no recovery so CI fails on the first report.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(TBB 2021 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(octomap REQUIRED)

add_subdirectory(engine)
add_subdirectory(components)
add_subdirectory(systems)
add_subdirectory(sessions)
add_subdirectory(apps)

if(OHPRL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(OHPRL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
