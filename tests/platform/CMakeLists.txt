# The tests of platform/, in subfolders named for its source folders
# (config/, process/, report/, trace/, traversal/, vp/; vp/test_platform.cpp also runs the traversal
# stub on the whole platform); the command's own tests (cli.*) below, with the
# scripts they run beside this file.
# bvh_output and bvh_process only: this binary has no sc_main, so nothing in it may link SystemC.
bvhsim_add_test(test_report
  SOURCES report/test_tree_json.cpp process/test_atomic_file.cpp report/test_format.cpp process/test_child_process.cpp
  LIBS bvh_output)
bvhsim_add_test(test_trace SYSTEMC
  SOURCES trace/test_trace.cpp
  LIBS bvh_platform bvh_models bvh_scenes)
bvhsim_add_test(test_config SYSTEMC
  SOURCES config/test_config.cpp config/test_parameter_table.cpp
  LIBS bvh_platform)
target_compile_definitions(test_config PRIVATE BVHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The ray queries the traversal's walks share (traversal/): header-only, no SystemC.
bvhsim_add_test(test_traversal
  SOURCES traversal/test_ray_query.cpp
  LIBS bvh_output)
# The platform's units alone (vp/).
bvhsim_add_test(test_vp SYSTEMC
  SOURCES vp/test_memory_router.cpp
  LIBS bvh_platform)
# The report writers (report/): SYSTEMC for the sc_main bvh_platform's link needs.
bvhsim_add_test(test_report_writers SYSTEMC
  SOURCES report/test_report_writers.cpp report/test_paper_comparison.cpp
  LIBS bvh_platform)
target_compile_definitions(test_report_writers PRIVATE BVHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       BVHSIM_PAPER_FIGURES="${BVHSIM_PAPER_FIGURES}")
bvhsim_add_test(test_platform SYSTEMC
  SOURCES vp/test_platform.cpp process/test_level_codec.cpp report/test_hw_stats.cpp progress/test_progress.cpp
  LIBS bvh_platform bvh_models bvh_scenes)
# The CPU platform (cpu/, vp/cpu_platform): only when configured with the cross compiler and Unicorn.
if(BVHSIM_CPU)
  bvhsim_add_test(test_cpu_platform SYSTEMC
    SOURCES cpu/test_cpu_platform.cpp
    LIBS bvh_platform bvh_models bvh_scenes)
  target_include_directories(test_cpu_platform PRIVATE ${PROJECT_SOURCE_DIR}/platform/firmware)
endif()

# The command itself, through cli_check.cmake: exit code, message, files.
# bvhsim_cli_test(name RC <0|nonzero> [REGEX re] [NOT_REGEX re] [FILE f] [NO_FILE f] ARGS ...)
function(bvhsim_cli_test name)
  cmake_parse_arguments(T "" "RC;REGEX;NOT_REGEX;FILE;NO_FILE;FILE_EXISTS" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:bvhsim>|${args}" -DRC=${T_RC}
            "-DREGEX=${T_REGEX}" "-DNOT_REGEX=${T_NOT_REGEX}" -DFILE=${T_FILE} -DNO_FILE=${T_NO_FILE} -DFILE_EXISTS=${T_FILE_EXISTS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
endfunction()

set(out ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
file(MAKE_DIRECTORY ${out})
bvhsim_cli_test(help RC 0 REGEX "--tree-out" ARGS --help)
bvhsim_cli_test(list_scenes RC 0 REGEX "cloth" ARGS --list-scenes)
# The version is the project's (project(bvhsim VERSION ...), the package's version file too), alone on its line.
string(REPLACE "." "\\." _version_re "${PROJECT_VERSION}")
bvhsim_cli_test(version RC 0 REGEX "^bvhsim ${_version_re} $" ARGS --version)
bvhsim_cli_test(default_scene RC 0 REGEX "SAH vs sweep +[0-9.]+ %.*cycles +[0-9]+ .*fidelity +transaction +[0-9]+ cycles, error" ARGS --json ${out}/default.json)
bvhsim_cli_test(missing_file RC nonzero REGEX "/nonexistent/scene.glb" ARGS /nonexistent/scene.glb)
bvhsim_cli_test(unknown_scene RC nonzero REGEX "no-such-scene" ARGS no-such-scene)
bvhsim_cli_test(bad_bins RC nonzero REGEX "bins = 1" NO_FILE ${out}/bad.json ARGS --bins 1 --json ${out}/bad.json)
bvhsim_cli_test(bad_builder RC nonzero REGEX "builder" ARGS --builder magic)
bvhsim_cli_test(unwritable_output RC nonzero REGEX "/nonexistent-dir/t.json" ARGS --tree-out /nonexistent-dir/t.json)
bvhsim_cli_test(sweep_builder RC 0 REGEX "builder +sweep" ARGS --builder sweep)
bvhsim_cli_test(trace_dump RC 0 REGEX "DRAM traffic" FILE_EXISTS ${out}/trace/bandwidth.csv
  ARGS cloth --fidelity transaction --no-sweep --trace ${out}/trace)
file(WRITE ${out}/unknown_key.json "{\"upper\": {\"ram_pairz\": 2}}")
file(WRITE ${out}/bad_range.json "{\"subtree\": {\"threads\": 0}}")
bvhsim_cli_test(print_config RC 0 REGEX "\"threads\": 8.*\"ram_pairs\": 2" ARGS --print-config)
bvhsim_cli_test(config_override RC 0 REGEX "\"ram_pairs\": 4"
  ARGS --config ${PROJECT_SOURCE_DIR}/platform/configs/standard.json --pairs 4 --print-config)
bvhsim_cli_test(config_unknown_key RC nonzero REGEX "unknown_key.json: upper.ram_pairz: unknown key"
  ARGS --config ${out}/unknown_key.json)
bvhsim_cli_test(config_bad_range RC nonzero REGEX "threads = 0" ARGS --config ${out}/bad_range.json)
# §4.6.3's scaled-down instantiation ships as a configuration; every run reports its cost.
bvhsim_cli_test(config_scaled_down RC 0
  REGEX "R 1 RAM pairs .*S 1 subtree builders .* 250 MHz.*area .65 nm. +[0-9.]+ mm2: 1 x 31.88 per subtree builder.*energy per build +[0-9.]+ mJ.*power +[0-9.]+ W average.*its DRAM energy [0-9.]+ mJ"
  ARGS --config ${PROJECT_SOURCE_DIR}/platform/configs/scaled_down.json --fidelity transaction --no-sweep)
# The largest instantiation the model allows: 32 channels and the registers of 16 pairs on the map.
bvhsim_cli_test(sixteen_pairs_and_builders RC 0 REGEX "R 16 RAM pairs \\(32 channels\\), S 16 subtree builders"
  ARGS random-soup --pairs 16 --builders 16 --handoff 512 --fidelity transaction --no-sweep --no-traversal)
bvhsim_cli_test(trace_needs_hw RC nonzero REGEX "--trace needs --builder hw" ARGS --builder reference --trace ${out}/t2)
if(EXISTS ${BVHSIM_SHARED_SCENES}/legocar_tinybvh.glb)
  bvhsim_cli_test(shared_scene_tree_out RC 0 REGEX "triangles +10992.*SAH vs sweep +[0-9.]+ %"
    FILE ${out}/legocar_tree.json
    ARGS ${BVHSIM_SHARED_SCENES}/legocar_tinybvh.glb --builder reference --tree-out ${out}/legocar_tree.json)
endif()

# Bad parameters are refused by key and option, with their real range (issue 9).
bvhsim_cli_test(check_every_zero RC 2 REGEX "traversal.check_every = 0 \\(--check-every\\): must be in \\[1, 4294967295\\]"
  ARGS --check-every 0)
bvhsim_cli_test(trace_window_zero RC 2 REGEX "trace.window_cycles = 0 \\(--trace-window\\): must be in \\[1, 4294967295\\]"
  NO_FILE ${out}/tw0/bandwidth.csv ARGS --trace ${out}/tw0 --trace-window 0)
bvhsim_cli_test(clock_under_a_picosecond RC 2 REGEX "subtree.clock_period_ns = 0.0001 \\(--clock-ns\\): must be in \\[0.01, 1000\\]"
  ARGS --clock-ns 1e-4)
bvhsim_cli_test(config_is_a_directory RC 2 REGEX "cli_out: is a directory" ARGS --config ${out})
bvhsim_cli_test(buffer_capacity_bounded RC 2 REGEX "subtree.buffer_capacity = 100000000 \\(--buffer-capacity\\): must be in \\[1, 65536\\]"
  ARGS --buffer-capacity 100000000)
bvhsim_cli_test(camera_rays_bounded RC 2 REGEX "traversal.camera_rays = 100000 \\(--camera-rays\\): must be in \\[0, 2048\\]"
  ARGS --camera-rays 100000)
bvhsim_cli_test(random_rays_bounded RC 2 REGEX "traversal.random_rays = 4294967295 \\(--random-rays\\)"
  ARGS --random-rays 4294967295)
bvhsim_cli_test(frames_bounded RC 2 REGEX "--frames = 0: must be in \\[1, 1000\\]" ARGS --frames 0)
bvhsim_cli_test(max_leaf_blames_itself RC 2
  REGEX "build.max_leaf = 4000 \\(--max-leaf\\): must be at most subtree.buffer_capacity \\(--buffer-capacity\\), 2048"
  ARGS --max-leaf 4000)
file(WRITE ${out}/group_type.json "{\"upper\": 3}")
file(WRITE ${out}/string_number.json "{\"upper\": {\"ram_pairs\": \"2\"}}")
file(WRITE ${out}/quantum_zero.json "{\"upper\": {\"quantum_cycles\": 0}}")
file(WRITE ${out}/overlap.json "{\"upper\": {\"ram_pairs\": 8}, \"dram\": {\"size_bytes\": 137438953472}}")
bvhsim_cli_test(config_group_wrong_type RC 2 REGEX "group_type.json: upper: expected an object of keys, got 3"
  ARGS --config ${out}/group_type.json)
bvhsim_cli_test(config_string_number RC 2 REGEX "upper.ram_pairs \\(--pairs\\): expected a whole number in \\[1, 16\\], got \"2\""
  ARGS --config ${out}/string_number.json)
bvhsim_cli_test(config_quantum_zero RC 2 REGEX "upper.quantum_cycles = 0: must be in \\[1, 1048576\\]"
  ARGS --config ${out}/quantum_zero.json)
bvhsim_cli_test(config_channels_overlap_registers RC 2 REGEX "dram.size_bytes = 137438953472: the 16 channels would overlap"
  ARGS --config ${out}/overlap.json)
# Options the run would ignore are refused.
bvhsim_cli_test(conflict_subtree_frames RC 1 REGEX "--frames needs --builder hw \\(it has no effect with --builder subtree\\)"
  ARGS --builder subtree --frames 3)
bvhsim_cli_test(conflict_reference_pairs RC 1 REGEX "--pairs needs --builder hw" ARGS --builder reference --pairs 4)
bvhsim_cli_test(conflict_reference_threads RC 1 REGEX "--threads needs --builder hw or subtree" ARGS --builder sweep --threads 4)
bvhsim_cli_test(conflict_no_traversal_rays RC 1 REGEX "--camera-rays has no effect without the traversal"
  ARGS --no-traversal --camera-rays 4)
bvhsim_cli_test(conflict_trace_window_alone RC 1 REGEX "--trace-window has no effect without --trace" ARGS --trace-window 10)
# The builder's by-initiator line is its own initiators; the host is listed apart.
bvhsim_cli_test(by_initiator_without_host RC 0 REGEX "by initiator +upper[^\n]*tree_writer [0-9./]+ MB read/written +DRAM footprint"
  ARGS --fidelity transaction --no-sweep --no-traversal)

# The hardware's tree counts are the reference builder's for the same tree, and
# the traversal stub's bytes by initiator are those it read (issue 9, items 3, 5).
function(bvhsim_json_test name scene)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND}
            "-DCMD_A=$<TARGET_FILE:bvhsim>|${scene}|--builder|reference|--no-sweep|--json|${out}/${name}_ref.json"
            "-DCMD_B=$<TARGET_FILE:bvhsim>|${scene}|--fidelity|transaction|--no-sweep|--json|${out}/${name}_hw.json"
            -DA=${out}/${name}_ref.json -DB=${out}/${name}_hw.json
            "-DKEYS=tree.oversize_leaves|tree.centre_fallbacks|tree.prim_visits|tree.leaves"
            "-DSAME_IN_B=hardware.0.dram.platform_initiators.1.bytes_read=traversal.bytes_read"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/json_check.cmake)
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
endfunction()
bvhsim_json_test(hw_tree_counts_degenerate degenerate-identical)
# Every frame is built at both levels and compared (issue 9 item 6): the summary
# lists each frame's error, the JSON each level's frames, the transaction level's
# with the detailed level's cycles beside it.
bvhsim_cli_test(fidelity_every_frame RC 0
  REGEX "fidelity by frame +frame 1: transaction [0-9]+, detailed [0-9]+ cycles; error [-+]?[0-9]+ cycles \\([-+]?[0-9.]+ ms\\), [-+][0-9.]+ % +frame 2: .* +frame 3: transaction [0-9]+, detailed"
  ARGS few-prims --frames 3 --no-sweep)
add_test(NAME cli.fidelity_every_frame_json
  COMMAND ${CMAKE_COMMAND}
          "-DCMD_A=$<TARGET_FILE:bvhsim>|few-prims|--frames|3|--fidelity|transaction|--no-sweep|--json|${out}/frames_t.json"
          "-DCMD_B=$<TARGET_FILE:bvhsim>|few-prims|--frames|3|--no-sweep|--json|${out}/frames_both.json"
          -DA=${out}/frames_t.json -DB=${out}/frames_both.json
          "-DKEYS=hardware.0.frames.1.cycles|hardware.0.frames.2.cycles"
          "-DSAME_IN_B=hardware.0.frames.2.detailed_cycles=hardware.1.frames.2.cycles|hardware.0.frames.1.detailed_cycles=hardware.1.frames.1.cycles|hardware.0.frames.1.cycles=host.frame_cycles.1|hardware.0.frames.0.cycles=hardware.0.cycles"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/json_check.cmake)
set_tests_properties(cli.fidelity_every_frame_json PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# The JSON's configuration blocks are --print-config's values for the same run
# (issue 14: both are written from run_config's field table), with options and
# a configuration file away from the defaults. Not subtree_builders: the report
# has the builders elaborated (one for a scene that fits one), --print-config
# those configured.
file(WRITE ${out}/config_block.json "{\"dram\": {\"model\": \"simple\", \"ddr\": {\"cl\": 9}}, \"upper\": {\"quantum_cycles\": 300}, \"subtree\": {\"fifo_depth\": 3}}")
set(config_block_args --config|${out}/config_block.json|--pairs|3|--pu|2|--handoff|1000|--bins|8|--kt|0.5)
add_test(NAME cli.json_config_is_print_config
  COMMAND ${CMAKE_COMMAND}
          "-DCMD_A=$<TARGET_FILE:bvhsim>|few-prims|${config_block_args}|--fidelity|transaction|--no-sweep|--print-config"
          "-DCMD_B=$<TARGET_FILE:bvhsim>|few-prims|${config_block_args}|--fidelity|transaction|--no-sweep|--json|${out}/config_block_run.json"
          -DA_FROM_STDOUT=1 -DA=${out}/config_block_print.json -DB=${out}/config_block_run.json
          "-DACROSS=dram=hardware.0.config.dram|build=params|upper.ram_pairs=hardware.0.config.ram_pairs|upper.handoff_threshold=hardware.0.config.handoff_threshold|upper.quantum_cycles=hardware.0.config.quantum_cycles|upper.prim_record_bytes=hardware.0.config.prim_record_bytes|upper.read_ahead_bursts=hardware.0.config.read_ahead_bursts|upper.tree_channel=hardware.0.config.tree_channel|subtree.partitioning_units=hardware.0.config.subtree.partitioning_units|subtree.threads=hardware.0.config.subtree.threads|subtree.buffer_capacity=hardware.0.config.subtree.buffer_capacity|subtree.clock_period_ns=hardware.0.config.subtree.clock_period_ns"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/json_check.cmake)
set_tests_properties(cli.json_config_is_print_config PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# A wide stack too shallow for the scene stops the run by name (exit 3), and
# nothing is written (issue 9 item 25).
file(WRITE ${out}/stack_depth_4.json "{\"subtree\": {\"stack_depth\": 4}}")
bvhsim_cli_test(stack_depth_exceeded RC 3
  REGEX "error: .*subtree_0.control: thread [0-9]+'s wide stack is full: node [0-9]+ does not fit its depth of 4 elements \\(subtree.stack_depth\\)"
  NOT_REGEX "In file|cycles +[0-9]+ \\(" NO_FILE ${out}/stack_depth_4_out.json
  ARGS --config ${out}/stack_depth_4.json --no-sweep --json ${out}/stack_depth_4_out.json)
# What area and energy are priced for (issue 21, item 3): the default scene fits
# one subtree builder, so it is priced with one; all four channels are charged,
# the background apart and the pricing of the three the build used beside it.
bvhsim_cli_test(cost_says_what_is_priced RC 0
  REGEX "priced +R 2, S 1, P 4, T 8: the subtree builders as elaborated for this scene, the whole upper builder; DRAM: 4 of 4 channels \\(all, used or not\\) .*area \\(65 nm\\).* .*energy per build +[0-9.]+ mJ.*  +without the DRAM's background [0-9.]+ mJ; pricing only the 3 channels the build used [0-9.]+ mJ \\(background [0-9.]+\\)"
  ARGS --fidelity transaction --no-sweep --no-traversal)
bvhsim_cli_test(cost_priced_as_configured RC 0
  REGEX "priced +R 2, S 2, P 4, T 8 as configured; DRAM: 4 of 4 channels"
  ARGS cloth --fidelity transaction --no-sweep --no-traversal)
bvhsim_cli_test(hw_oversize_leaf_shown RC 0 REGEX "degenerate +1 oversize leaves"
  ARGS degenerate-identical --fidelity transaction --no-sweep)
# --cpu riscv (issue 22): the firmware drives the builder and traces the rays;
# exit 0 means the tree was the reference builder's (the command checks it).
if(BVHSIM_CPU AND EXISTS ${BVHSIM_SHARED_SCENES}/horse_ajc.glb)
  set(horse ${BVHSIM_SHARED_SCENES}/horse_ajc.glb)
  add_test(NAME cli.cpu_riscv_horse
    COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:bvhsim>|${horse}|--cpu|riscv|--fidelity|transaction|--no-sweep|--json|${out}/cpu_horse.json|--tree-out|${out}/cpu_horse_tree.json"
            -DJSON=${out}/cpu_horse.json -DSTUB_JSON=${out}/stub_horse.json
            "-DSTUB_CMD=$<TARGET_FILE:bvhsim>|${horse}|--fidelity|transaction|--no-sweep|--no-traversal|--json|${out}/stub_horse.json"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cpu_json_check.cmake)
  set_tests_properties(cli.cpu_riscv_horse PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
  bvhsim_cli_test(cpu_summary_line RC 0
    REGEX "cpu +rv64imafdc at 1 GHz, CPI 1: [1-9][0-9]* instructions, [0-9]+ cycles \\(program [0-9]+, wait [0-9]+, traverse [0-9]+\\), interrupt to wake [0-9]+ cycles; 2048 rays, [0-9]+ hits \\(stub [0-9]+, match\\)"
    ARGS ${horse} --cpu riscv --fidelity transaction --no-sweep)
endif()
bvhsim_cli_test(cpu_needs_hw RC nonzero REGEX "--cpu riscv needs --builder hw" ARGS --builder reference --cpu riscv)
bvhsim_cli_test(cpu_one_frame RC nonzero REGEX "--frames with --cpu riscv" ARGS --cpu riscv --frames 2)
bvhsim_cli_test(cpu_no_waveform RC 1 REGEX "--vcd with --cpu riscv: .*no --trace or --vcd output" NO_FILE ${out}/cpu.vcd ARGS --cpu riscv --vcd ${out}/cpu.vcd)
bvhsim_cli_test(cpu_unknown RC nonzero REGEX "--cpu" ARGS --cpu arm)

if(EXISTS ${BVHSIM_SHARED_SCENES}/legocar_tinybvh.glb)
  set(lego ${BVHSIM_SHARED_SCENES}/legocar_tinybvh.glb)
  bvhsim_json_test(hw_tree_counts_legocar ${lego})
  # "vs the paper" only for the standard instantiation; otherwise what differs.
  bvhsim_cli_test(paper_standard RC 0 REGEX "vs the paper +Toasters \\(11k\\) \\(stand-in\\): build [0-9.]+ ms vs [0-9.]+ ms \\([-+0-9]+ %\\), DRAM [0-9.]+ MiB vs 2 MB \\([-+0-9]+ %; the paper's MB read as MiB\\)"
    ARGS ${lego} --fidelity transaction --no-sweep --no-traversal)
  bvhsim_cli_test(paper_threads RC 0 REGEX "vs the paper +Toasters \\(11k\\): not compared, not the standard instantiation \\(subtree.threads 4 \\(standard 8\\)\\)"
    ARGS ${lego} --fidelity transaction --no-sweep --no-traversal --threads 4)
  bvhsim_cli_test(paper_kt RC 0 REGEX "not compared, not the standard instantiation \\(build.k_t 3.0 \\(standard 1.0\\)\\)"
    ARGS ${lego} --fidelity transaction --no-sweep --no-traversal --kt 3)
  bvhsim_cli_test(paper_record_bytes RC 0 REGEX "not compared, [^\n]*upper.prim_record_bytes 40 \\(standard 24\\)"
    ARGS ${lego} --fidelity transaction --no-sweep --no-traversal --record-bytes 40)
endif()

# SCENE as a directory or an extensionless file; the triangle limit (issue 9).
file(MAKE_DIRECTORY ${out}/scene_dir)
file(WRITE ${out}/scene_noext "not a scene")
file(WRITE ${out}/max_triangles_zero.json "{\"scene\": {\"max_triangles\": 0}}")
bvhsim_cli_test(scene_directory RC nonzero REGEX "scene_dir: is a directory" ARGS ${out}/scene_dir)
bvhsim_cli_test(scene_no_extension RC nonzero REGEX "scene_noext: not a glTF file" ARGS ${out}/scene_noext)
bvhsim_cli_test(max_triangles_refused RC nonzero
  REGEX "default.glb: expands to 5020 triangles .*limit of 5019 \\(--max-triangles, scene.max_triangles\\)"
  ARGS ${PROJECT_SOURCE_DIR}/scenes/data/default.glb --max-triangles 5019 --builder reference)
bvhsim_cli_test(max_triangles_exact RC 0 REGEX "triangles +5020"
  ARGS ${PROJECT_SOURCE_DIR}/scenes/data/default.glb --max-triangles 5020 --builder reference --no-sweep)
bvhsim_cli_test(max_triangles_range RC nonzero REGEX "scene.max_triangles = 0 \\(--max-triangles\\): must be in \\[1, 2147483647\\]"
  ARGS --config ${out}/max_triangles_zero.json)

# Output paths (issue 9, items 16-18 and 20).
# A missing folder is found before the simulation: no summary, nothing simulated.
bvhsim_cli_test(output_folder_checked_first RC nonzero REGEX "nodir/x.json: cannot open for writing: the folder .*nodir does not exist"
  NOT_REGEX "cycles|triangles" ARGS cloth --json ${out}/nodir/x.json)
bvhsim_cli_test(output_device_refused RC nonzero REGEX "/dev/null: is a device, not a regular file" ARGS --json /dev/null)
# --json names the folder the trace then makes: the JSON fails after the run,
# and the summary is still printed before the error.
bvhsim_cli_test(summary_despite_failed_output RC nonzero REGEX "DRAM traffic.*json_is_trace_dir: is a directory"
  ARGS --fidelity transaction --no-sweep --trace ${out}/json_is_trace_dir --json ${out}/json_is_trace_dir)
# The folder must not exist before the run (the test's own earlier run made it).
add_test(NAME cli.summary_despite_failed_output_setup COMMAND ${CMAKE_COMMAND} -E rm -rf ${out}/json_is_trace_dir)
set_tests_properties(cli.summary_despite_failed_output_setup PROPERTIES FIXTURES_SETUP no_trace_dir)
set_tests_properties(cli.summary_despite_failed_output PROPERTIES FIXTURES_REQUIRED no_trace_dir)
# The progress line, forced on through a pipe: every phase, and the level, in order.
# The detailed level runs in a child process (--fidelity both): the line waits for it.
bvhsim_cli_test(progress_phases RC 0
  REGEX "loading scene.*upload .transaction level.*build .transaction level.: cycle [0-9]+ of the build.*traversal .transaction level.: [0-9]+ tree reads.*waiting for the detailed level.*sweep build.*writing outputs"
  ARGS --camera-rays 8 --random-rays 64)
set_tests_properties(cli.progress_phases PROPERTIES ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE;BVHSIM_PROGRESS=1")
# SIGTERM and SIGINT during a traced run leave no temporary file behind.
add_test(NAME cli.signal_removes_temporaries
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_signal_cleanup.sh $<TARGET_FILE:bvhsim> ${out}/signal)
set_tests_properties(cli.signal_removes_temporaries PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# --fidelity both runs its levels in two processes: the same figures as one at
# a time, and a level's process that dies is named (issue 10, item 3).
foreach(mode same killed)
  add_test(NAME cli.both_levels_${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_both_levels.sh $<TARGET_FILE:bvhsim> ${out}/both_${mode} ${mode})
  set_tests_properties(cli.both_levels_${mode} PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
endforeach()

# Animations (--animation, --fps, --all-frames) and --frames on a static scene:
# every frame's tree is the reference's and every frame's traversal agrees with
# brute force (exit 3 otherwise); the refusals by name.
bvhsim_cli_test(static_frames_five RC 0
  REGEX "frames +5 rebuilds of the same scene; every tree equal to the reference builder's for its frame.*640 rays checked against brute force over the frames, 0 mismatches"
  ARGS default --frames 5 --fidelity transaction --no-sweep --camera-rays 8 --random-rays 64 --check-every 1)
bvhsim_cli_test(animation_cloth_frames RC 0
  REGEX "frames +3 at 30.00 fps of animation 'drape' .*every tree equal to the reference builder's.*rebuild vs refit +SAH rebuilt"
  FILE_EXISTS ${out}/cloth_frames.json
  ARGS cloth --animation drape --frames 3 --fidelity transaction --no-sweep --camera-rays 8 --random-rays 64 --json ${out}/cloth_frames.json)
bvhsim_cli_test(animation_fps_positive RC 2 REGEX "--fps = 0.000000: must be a number > 0" ARGS cloth --animation 0 --fps 0)
bvhsim_cli_test(animation_builtin_without RC 2 REGEX "built-in scene 'room' has no animations" ARGS room --animation 0)
bvhsim_cli_test(animation_unknown RC 2 REGEX "cloth: no animation 'wave' \\(it has 1: 0 'drape'\\)" ARGS cloth --animation wave)
bvhsim_cli_test(animation_fps_alone RC 1 REGEX "--fps needs --animation" ARGS default --fps 24)
bvhsim_cli_test(animation_all_and_frames RC 1 REGEX "--all-frames and --frames exclude each other"
  ARGS cloth --animation 0 --all-frames --frames 2)
bvhsim_cli_test(animation_needs_hw RC 1 REGEX "--animation needs --builder hw" ARGS cloth --animation 0 --builder reference)
if(EXISTS ${BVHSIM_SHARED_SCENES}/animated/Horse_morph.glb)
  set(anim ${BVHSIM_SHARED_SCENES}/animated)
  # The smallest shared animation, every frame of its clip at 30 fps; the others a few frames each.
  bvhsim_cli_test(animation_horse_all_frames RC 0
    REGEX "frames +46 at 30.00 fps of animation 'horse_A_' \\(t = 0 to 1.500 s.*every tree equal to the reference builder's"
    ARGS ${anim}/Horse_morph.glb --animation 0 --all-frames --fidelity transaction --no-sweep --camera-rays 8 --random-rays 32)
  foreach(scene BrainStem_skinned RobotExpressive_skin_morph Soldier_skinned Xbot_skinned)
    bvhsim_cli_test(animation_${scene}_frames RC 0
      REGEX "frames +3 at 10.00 fps of animation .*every tree equal to the reference builder's"
      ARGS ${anim}/${scene}.glb --animation 0 --fps 10 --frames 3 --fidelity transaction --no-sweep --camera-rays 8 --random-rays 32)
  endforeach()
  bvhsim_cli_test(animation_file_without RC 2 REGEX "legocar_tinybvh.glb: has no animations"
    ARGS ${BVHSIM_SHARED_SCENES}/legocar_tinybvh.glb --animation 0)
  bvhsim_cli_test(animation_file_unknown RC 2 REGEX "Horse_morph.glb: no animation 'Gallop' \\(the file has 1: 0 'horse_A_'\\)"
    ARGS ${anim}/Horse_morph.glb --animation Gallop)
endif()

# Issue 21: bad inputs and outputs refused by name, one frame numbering, the
# traversal's host time said for what it is.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals.cmake)
# A frame that cannot be evaluated (a vertex past float's range at t = 1/30 s)
# exits 2 naming the scene at every level, not 3 from an exception that
# escaped the host's SystemC thread (issue 21, item 18).
add_test(NAME cli.bad_frame_is_bad_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_frame.py $<TARGET_FILE:bvhsim> ${out}/bad_frame)
set_tests_properties(cli.bad_frame_is_bad_input PROPERTIES TIMEOUT 120 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# --dram-channels used|all: the total energy of `used` is what an `all` run
# states beside its total, and the summary's `priced` row says which (issue 21, item 3).
add_test(NAME cli.dram_channels_used_or_all
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_dram_channels.py $<TARGET_FILE:bvhsim> ${out}/dram_channels)
set_tests_properties(cli.dram_channels_used_or_all PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# Issue 25, item 1: the trace's DRAM-simulator files (DRAMSys .stl, Ramulator 2
# LoadStoreTrace, one of each per channel) hold every request of transactions.csv.
add_test(NAME cli.trace_dram_simulator_formats
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trace_formats_check.py $<TARGET_FILE:bvhsim> ${out}/trace_formats)
# The same at a builder clock that is not the DRAM's (250 against 500 MHz): the
# traces' times are DRAM cycles and say so.
add_test(NAME cli.trace_dram_simulator_formats_scaled_down
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trace_formats_check.py $<TARGET_FILE:bvhsim> ${out}/trace_formats_sd
          --config ${PROJECT_SOURCE_DIR}/platform/configs/scaled_down.json)
set_tests_properties(cli.trace_dram_simulator_formats cli.trace_dram_simulator_formats_scaled_down
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# Issue 25, item 4: cost.tech_nm 28 gives Viitanen et al.'s 5.9 mm2 per standard
# subtree builder and names the rule; the trace's power per window.
add_test(NAME cli.tech_nm_and_power_per_window
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_tech_power.py $<TARGET_FILE:bvhsim> ${out}/tech_power)
set_tests_properties(cli.tech_nm_and_power_per_window PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# Issue 23 item 2: the option and --config refuse a value just outside each
# bound of models/parameters/parameters.def with one message, and take the bound.
add_test(NAME cli.parameter_bounds_are_the_tables
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_parameter_bounds.py $<TARGET_FILE:bvhsim> ${out}/bounds)
set_tests_properties(cli.parameter_bounds_are_the_tables PROPERTIES TIMEOUT 120 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
file(WRITE ${out}/tech_7nm.json "{\"cost\": {\"tech_nm\": 7}}")
bvhsim_cli_test(tech_nm_out_of_range RC 2 REGEX "cost.tech_nm = 7: must be in \\[22, 90\\]"
  ARGS --config ${out}/tech_7nm.json --print-config)
# Issue 25, item 3: --vcd's header, signal count and window, its busy signals
# against the trace of the same run, the same simulation with it and without.
add_test(NAME cli.vcd_waveform
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vcd_check.py $<TARGET_FILE:bvhsim> ${out}/vcd)
set_tests_properties(cli.vcd_waveform PROPERTIES TIMEOUT 300 ENVIRONMENT "SC_COPYRIGHT_MESSAGE=DISABLE")
# A build that fails once the trace is open (a stack too shallow: exit 3) leaves
# none of them behind (they are atomic files too).
file(WRITE ${out}/shallow_stack.json "{\"subtree\": {\"stack_depth\": 1}}")
bvhsim_cli_test(trace_formats_not_left_by_a_failed_run RC 3 REGEX "wide stack is full"
  NO_FILE ${out}/failed_trace/dram_channel_0.stl
  ARGS --config ${out}/shallow_stack.json --fidelity transaction --no-sweep --trace ${out}/failed_trace)
