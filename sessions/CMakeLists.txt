# What a command starts, as one call each: a run, a training, an evaluation, a recording, a
# classifier's training, the beta field; and what runs leave behind (metrics, plots, profiles,
# learner.csv, videos). The CLI (apps/ohprl) parses arguments and calls these.
add_library(ohprl_sessions
  beta_field_session.cc
  classifier_session.cc
  encoder_session.cc
  evaluation_session.cc
  experiment.cc
  experiment_archive.cc
  experiment_cell.cc
  experiment_curves.cc
  experiment_local.cc
  experiment_slurm.cc
  experiment_results.cc
  figure_style.cc
  inspection.cc
  learner_outputs.cc
  metrics_file.cc
  pipeline_session.cc
  progress.cc
  recording.cc
  run_checkpoints.cc
  run_outputs.cc
  session.cc
  training_session.cc
  live_view.cc
  video_recorder.cc)
target_link_libraries(ohprl_sessions PUBLIC ohprl_run ohprl_systems ohprl_plot ohprl_render
                                 PRIVATE opencv_videoio opencv_imgcodecs opencv_imgproc)

# the messages between a run and its viewer window (apps/viewer): no GL, no engine
add_library(ohprl_viewer_protocol viewer_protocol.cc region_boxes.cc)
target_include_directories(ohprl_viewer_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ohprl_sessions PUBLIC ohprl_viewer_protocol)
