# app/: the command line, config files (JSON), wiring. Qt Core for JSON and resources.

# The config/JSON layer and the batch runner, shared by the command line, the GUI and tests.
add_library(hil_app STATIC
  input_file.cpp
  output_file.cpp
  csv_reader.cpp
  cli_args.cpp
  json_reader.cpp
  json_strict.cpp
  config_overrides.cpp
  config_json.cpp
  config_save.cpp
  config_rig.cpp
  config_comedi.cpp
  config_adaptation.cpp
  config_replay.cpp
  config_fmu.cpp
  identify.cpp
  identify_command.cpp
  fmu_export.cpp
  export_fmu_command.cpp
  bench_fmu.cpp
  recording_file.cpp
  comedi_report.cpp
  config_sensing.cpp
  trajectory_file.cpp
  csv_writer.cpp
  daq_setup.cpp
  stop_signals.cpp
  json_fields.cpp
  run_summary.cpp
  step_response_summary.cpp
  rig_summary.cpp
  adaptation_summary.cpp
  batch_run.cpp
  batch_command.cpp
  paper_command.cpp
  presets_command.cpp
  bench_command.cpp
  study_adaptation.cpp
  study_command.cpp
  timer_test_command.cpp
  timer_test_load.cpp
  node_summary.cpp
  node_commands.cpp
  summary_columns.cpp
  sweep_sampling.cpp
  sweep_spec.cpp
  sweep_pool.cpp
  sweep_run.cpp
  sweep_results.cpp
  sweep_args.cpp
  sweep_command.cpp
  merge_command.cpp
  bench_sweep.cpp
  tuner.cpp
  tune_command.cpp
  daq_command.cpp
)
add_library(hil::app ALIAS hil_app)
target_link_libraries(hil_app PUBLIC hil::nodes)  # plant-node, controller-node
target_link_libraries(hil_app PUBLIC hil::core hil::daq hil::fmi hil::rt_worker Qt6::Core)
target_link_libraries(hil_app PRIVATE hil_version)
# The presets and sweep specs are compiled in (":/presets/NAME.json", ":/sweeps/NAME.json"), so
# the binary runs from anywhere (study adaptation runs wearer_spread).
# qt_add_resources on a static library makes an object library that every consumer links.
file(GLOB preset_files ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
file(GLOB sweep_files ${PROJECT_SOURCE_DIR}/resources/sweeps/*.json)
qt_add_resources(hil_app presets PREFIX / BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${preset_files} ${sweep_files})
# The joint FMU's binary (fmi/), so export-fmu needs no file beside hilbench.
set_source_files_properties(${HIL_JOINT_FMU_BINARY} PROPERTIES GENERATED TRUE)
# qt_add_resources makes an object library of its own on a static library: that target (not
# only hil_app) must wait for the .so, or a fresh Makefile build finds no rule for the file.
qt_add_resources(hil_app joint_fmu PREFIX /fmi BASE ${PROJECT_BINARY_DIR}/fmi
  FILES ${HIL_JOINT_FMU_BINARY} OUTPUT_TARGETS joint_fmu_resource_targets)
add_dependencies(hil_app hil_joint_fmu)
foreach(target IN LISTS joint_fmu_resource_targets)
  add_dependencies(${target} hil_joint_fmu)
endforeach()

# The command table (every command's row and handler) sits above ui: the window's commands are
# rows too. hilbench is main() over it; tst_app_commands checks the table itself.
add_library(hil_commands STATIC command_table.cpp)
target_link_libraries(hil_commands PUBLIC hil::app PRIVATE hil_version)
if(HILBENCH_BUILD_GUI)
  target_link_libraries(hil_commands PRIVATE hil::ui)
  target_compile_definitions(hil_commands PRIVATE HILBENCH_HAS_GUI)
endif()

add_executable(hilbench main.cpp)
target_link_libraries(hilbench PRIVATE hil_commands)
set_target_properties(hilbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS hilbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
