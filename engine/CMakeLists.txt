# The ECS core and the libraries systems share. One library per layer; each depends only on the
# layers below it: core <- schedule <- pipeline <- run; plot and testing on the side.

add_library(ohprl_core
  core/atomic_file.cc
  core/crc32c.cc
  core/data_registry.cc
  core/declaration.cc
  core/deferred_signals.cc
  core/errors.cc
  core/phase.cc
  core/system_context.cc
  core/text_format.cc
  core/world.cc)
target_include_directories(ohprl_core PUBLIC ${PROJECT_SOURCE_DIR})

add_library(ohprl_schedule
  schedule/duration_histogram.cc
  schedule/executor.cc
  schedule/profile_report.cc
  schedule/profiler.cc
  schedule/schedule.cc
  schedule/serial_executor.cc
  schedule/tbb_executor.cc
  schedule/world_setup.cc)
target_link_libraries(ohprl_schedule PUBLIC ohprl_core TBB::tbb)
if(OHPRL_SANITIZE)
  # oneTBB 2021.8's flow-graph headers downcast task memory before the task's vptr is set
  # (_flow_graph_impl.h:368); only this file instantiates them, so only it skips the vptr check.
  set_source_files_properties(schedule/tbb_executor.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
if(OHPRL_TSAN)
  # Debian's libtbb is not instrumented, so oneTBB's header code (task objects, the flow graph's
  # caches) must not be either: instrumented, it races with the library's uninstrumented half.
  # This file is where it is instantiated; it states the graph's happens-before edges to TSan
  # itself (thread_sanitizer.h), and the systems it runs are instrumented as everywhere.
  set_source_files_properties(schedule/tbb_executor.cc PROPERTIES COMPILE_OPTIONS -fno-sanitize=thread)
endif()

add_library(ohprl_pipeline
  pipeline/config_node.cc
  pipeline/param_spec.cc
  pipeline/params.cc
  pipeline/pipeline.cc
  pipeline/scalar_format.cc
  pipeline/system_registry.cc)
target_link_libraries(ohprl_pipeline PUBLIC ohprl_schedule yaml-cpp)

add_library(ohprl_run
  run/run_loop.cc
  run/training_run.cc
  run/stop_signal.cc)
target_link_libraries(ohprl_run PUBLIC ohprl_pipeline)

add_library(ohprl_nn nn/blas.cc nn/conv_encoder.cc nn/gemm.cc nn/gemm_backend.cc nn/onnx_writer.cc
  nn/safetensors.cc)
target_link_libraries(ohprl_nn PUBLIC ohprl_core Eigen3::Eigen PRIVATE yaml-cpp)
# Eigen's matrix products through OpenBLAS, which picks AVX2/AVX-512 kernels at run time
# (Eigen alone is built for the baseline x86-64 here: SSE2)
find_library(OPENBLAS_LIBRARY openblas REQUIRED)
target_compile_definitions(ohprl_nn PUBLIC EIGEN_USE_BLAS)
target_link_libraries(ohprl_nn PUBLIC ${OPENBLAS_LIBRARY})
# oneDNN's sgemm reaches AVX-512 whatever OPENBLAS_CORETYPE says (engine/nn/gemm_backend.h);
# without it the build has OpenBLAS alone
option(OHPRL_ONEDNN "run the networks' float products through oneDNN when it is installed" ON)
if(OHPRL_ONEDNN)
  find_library(DNNL_LIBRARY dnnl)
  find_path(DNNL_INCLUDE_DIR dnnl.h)
  find_library(GOMP_LIBRARY NAMES gomp libgomp.so.1)
endif()
if(OHPRL_ONEDNN AND DNNL_LIBRARY AND DNNL_INCLUDE_DIR AND GOMP_LIBRARY)
  target_compile_definitions(ohprl_nn PRIVATE OHPRL_HAVE_ONEDNN)
  target_include_directories(ohprl_nn SYSTEM PRIVATE ${DNNL_INCLUDE_DIR})
  target_link_libraries(ohprl_nn PUBLIC ${DNNL_LIBRARY} ${GOMP_LIBRARY})
  message(STATUS "matrix products: oneDNN (${DNNL_LIBRARY}) and OpenBLAS")
else()
  message(STATUS "matrix products: OpenBLAS only (apt-get install libdnnl-dev for oneDNN)")
endif()

# The learner's math below the components: transitions, the replay ring, the OHP-RL losses.
add_library(ohprl_learn learn/replay_ring.cc)
target_link_libraries(ohprl_learn PUBLIC ohprl_nn)

# Ray casting (Embree), occupancy (OctoMap) and the unsafe-region grid, for workspace safety.
add_library(ohprl_geometry
  geometry/occupancy_map.cc
  geometry/ray_scene.cc
  geometry/triangle_mesh.cc
  geometry/unsafe_grid.cc)
target_include_directories(ohprl_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ohprl_geometry SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(ohprl_geometry PUBLIC Eigen3::Eigen PRIVATE embree ${OCTOMAP_LIBRARIES})

add_library(ohprl_plot plot/line_plot.cc plot/field_plot.cc)
target_link_libraries(ohprl_plot PUBLIC ohprl_core PRIVATE ${OpenCV_LIBS})
target_include_directories(ohprl_plot PRIVATE ${OpenCV_INCLUDE_DIRS})

# Helpers for tests and benchmarks: the single-system harness and synthetic systems.
add_library(ohprl_testing
  testing/synthetic_systems.cc)
target_link_libraries(ohprl_testing PUBLIC ohprl_pipeline)
