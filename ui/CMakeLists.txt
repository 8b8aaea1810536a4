# ui/: the Qt Widgets workbench (hil_ui). Everything below it (app, rt_worker, daq, core) plus
# Qt Widgets, Qt Charts (the latency histogram) and QCustomPlot (the live plots).
if(NOT HILBENCH_BUILD_GUI)
  return()
endif()

find_package(Qt6 REQUIRED COMPONENTS Widgets Charts PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

add_library(hil_ui STATIC
  run_session.cpp
  run_bridge.cpp
  frame_rate.cpp
  run_history.cpp
  runs_panel.cpp
  config_diff.cpp
  parameter_table_model.cpp
  parameter_delegate.cpp
  parameter_panel.cpp
  exact_spin_box.cpp
  wave_editor.cpp
  controller_panel.cpp
  run_panel.cpp
  live_plot.cpp
  live_plot_compare.cpp
  run_trace.cpp
  plot_panel.cpp
  plot_panel_compare.cpp
  plot_panel_signals.cpp
  latency_chart.cpp
  status_panel.cpp
  dialog_folder.cpp
  recent_files.cpp
  dock_scroll.cpp
  main_window.cpp
  main_window_run.cpp
  main_window_files.cpp
  main_window_runs.cpp
  main_window_compare.cpp
  main_window_faults.cpp
  main_window_sensing.cpp
  fault_list_editor.cpp
  safety_editor.cpp
  faults_panel.cpp
  sensing_panel.cpp
  compare_table.cpp
  xy_plot.cpp
  column_display.cpp
  screenshot.cpp
  gui_bench.cpp
  results_figures.cpp
  results_plot.cpp
  figure_file.cpp
  identify_figure.cpp
  tune_dialog.cpp
  identify_dialog.cpp
  workbench.cpp
  about_box.cpp
  wheel_guard.cpp
)
add_library(hil::ui ALIAS hil_ui)
set_target_properties(hil_ui PROPERTIES AUTOMOC ON)
target_include_directories(hil_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hil_ui PUBLIC hil::app Qt6::Widgets Qt6::Charts Qt6::PrintSupport
                                    QCustomPlotQt6::QCustomPlotQt6)
# The About box names the version and the revision; the window's icon is the desktop file's.
target_link_libraries(hil_ui PRIVATE hil_version)
qt_add_resources(hil_ui icon PREFIX / BASE ${PROJECT_SOURCE_DIR}/resources/desktop
  FILES ${PROJECT_SOURCE_DIR}/resources/desktop/hilbench.svg)
