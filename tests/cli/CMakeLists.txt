# Error exits of every rg1 subcommand: the exit code and the message, with no sanitizer report.
# They run in the plain suite and in the ASan + UBSan suite alike, so the error paths that follow
# a SystemC run (approx, rtl) are exercised under the sanitizers (docs/robustness.md).
set(RG1_CLI_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(RG1_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR})
# A path below a regular file can never be written, not even by root.
set(RG1_UNWRITABLE ${RG1_CLI_DIR}/tiny.json/no/such.dir)

# rg1_error_test(NAME CODE TEXT ARGS...): `rg1 ARGS...` exits with CODE and says TEXT on stderr.
function(rg1_error_test name code text)
  add_test(NAME CliError.${name}
    COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/expect_exit.py ${code} "${text}" -- $<TARGET_FILE:rg1> ${ARGN})
  set_tests_properties(CliError.${name} PROPERTIES LABELS cli ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endfunction()

set(tiny ${RG1_CLI_DIR}/tiny.json)
# render: an output that cannot be written after each fidelity's run; per-frame output failing
# while the kernel is paused; inputs refused before any run.
foreach(fid functional approx rtl)
  rg1_error_test(Render_${fid}_UnwritableOut 1 "cannot" render ${tiny} --fidelity ${fid} --out ${RG1_UNWRITABLE}/x.png)
  rg1_error_test(Render_${fid}_UnwritableReport 1 "cannot write" render ${tiny} --fidelity ${fid} --report ${RG1_UNWRITABLE}/x.json)
endforeach()
rg1_error_test(Render_approx_UnwritableAllFrames 1 "cannot" render ${tiny} --out ${RG1_UNWRITABLE}/x.png --all-frames)
rg1_error_test(Render_approx_UnwritableCapture 1 "cannot write the capture" render ${tiny} --no-golden --capture ${RG1_UNWRITABLE}/x.rg1cap)
rg1_error_test(Render_SceneIsADirectory 1 "the path is a directory, not a regular file" render ${RG1_CLI_DIR})
rg1_error_test(Render_SceneIsADevice 1 "the path is a character device, not a regular file" render /dev/zero)
rg1_error_test(Render_FramebufferTooBig 1 "too_big_for_memory.json:3:15: error: out of video memory: the framebuffer"
  render ${RG1_CLI_DIR}/too_big_for_memory.json --no-golden)
rg1_error_test(Render_FramebufferTooBigForAnyBoard 1 "that is more than the largest board (--memory-mib 16) holds"
  render ${RG1_CLI_DIR}/too_big_for_memory.json --no-golden --memory-mib 16)
rg1_error_test(Render_FramebufferNamesTheOption 1 "needs_more_memory.json:2:15: error: out of video memory: the framebuffer (2 colour buffers, depth) needs 10485760 bytes, which makes 10485760 bytes of video memory in all; the board has 4194304; --memory-mib 10 would fit it (now 4)"
  render ${RG1_CLI_DIR}/needs_more_memory.json --no-golden)
# A mesh that does not fit is reported where the scene defines it: in the object, or in "meshes".
foreach(fid functional approx)
  rg1_error_test(Render_${fid}_MeshTooBig 1 "mesh_too_big.json:3:24: error: objects[0].mesh: out of video memory: a mesh of 130562 vertices and 783360 indices needs 6266932 bytes, which makes 6274628 bytes of video memory in all; the board has 4194304; --memory-mib 6 would fit it (now 4)"
    render ${RG1_CLI_DIR}/mesh_too_big.json --no-golden --fidelity ${fid})
endforeach()
rg1_error_test(Render_ListedMeshTooBig 1 "listed_mesh_too_big.json:5:5: error: meshes[1]: out of video memory: a mesh of 130562 vertices"
  render ${RG1_CLI_DIR}/listed_mesh_too_big.json --no-golden)
rg1_error_test(Render_BadOption 1 "pipes=3: out of range: expected one of 1, 2, 4" render ${tiny} --pipes 3)

# golden, quality, compare, diff, sweep, sweep-merge.
rg1_error_test(Golden_UnwritableOut 1 "cannot" golden ${tiny} --out ${RG1_UNWRITABLE}/x.png)
rg1_error_test(Golden_BadFrame 1 "--frame must be in 0..1" golden ${tiny} --out ${RG1_CLI_OUT}/g.png --frame 2)
rg1_error_test(Quality_UnwritableReport 1 "cannot" quality ${tiny} --samples-per-axis 2 --report ${RG1_UNWRITABLE}/q.json)
rg1_error_test(Compare_MissingImage 1 "no_such.png" compare ${RG1_CLI_DIR}/no_such.png ${RG1_CLI_DIR}/no_such.png)
rg1_error_test(Diff_MissingReport 1 "no_such.json" diff ${RG1_CLI_DIR}/no_such.json ${RG1_CLI_DIR}/no_such.json)
rg1_error_test(Sweep_UnwritableOutDir 1 "" sweep ${tiny} --set pipes=1,2 --out-dir ${RG1_UNWRITABLE})
rg1_error_test(Sweep_BadParameter 1 "no_such_parameter" sweep ${tiny} --set no_such_parameter=1 --out-dir ${RG1_CLI_OUT}/sweep)
rg1_error_test(SweepMerge_MissingDir 1 "no_such_dir" sweep-merge ${RG1_CLI_DIR}/no_such_dir --csv ${RG1_CLI_OUT}/m.csv)

# trace, chip, calibrate: a file that is missing or not a run, an unknown tunable, a calibration
# whose chip file cannot be written after its RTL runs.
rg1_error_test(Trace_SummaryMissingFile 1 "cannot read ${RG1_CLI_DIR}/no_such.json" trace summary ${RG1_CLI_DIR}/no_such.json)
rg1_error_test(Trace_SummaryNotARun 1 "neither an rg1 report (per_region) nor a Chrome trace (traceEvents)" trace summary ${tiny})
rg1_error_test(Trace_SummaryNotJson 1 "CMakeLists.txt: not JSON" trace summary ${RG1_CLI_DIR}/CMakeLists.txt)
rg1_error_test(Trace_DiffMissingReport 1 "cannot read ${RG1_CLI_DIR}/no_such.json" trace diff ${RG1_CLI_DIR}/no_such.json ${RG1_CLI_DIR}/no_such.json)
rg1_error_test(Chip_UnknownTunable 1 "no_such_parameter" chip --set no_such_parameter=1)
rg1_error_test(Chip_MissingChipFile 1 "no_such_chip.json" chip --chip ${RG1_CLI_DIR}/no_such_chip.json)
# The chip file is checked before the (long) fit: no training scene has run when it is refused.
add_test(NAME CliError.Calibrate_UnwritableOut
  COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/expect_exit.py 1 "c.json: cannot write the chip file (Not a directory); nothing was run"
          --absent "calibrate: ${tiny} (training)" -- $<TARGET_FILE:rg1> calibrate ${tiny} --out ${RG1_UNWRITABLE}/c.json)
add_test(NAME CliError.Calibrate_OutIsADirectory
  COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/expect_exit.py 1 "cannot write the chip file (Is a directory); nothing was run"
          --absent "(training)" -- $<TARGET_FILE:rg1> calibrate ${tiny} --out ${RG1_CLI_OUT})
set_tests_properties(CliError.Calibrate_UnwritableOut CliError.Calibrate_OutIsADirectory PROPERTIES LABELS cli
  ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# replay and dump: a capture made here, then errors after each fidelity's replay.
add_test(NAME CliError.Setup_Capture
  COMMAND $<TARGET_FILE:rg1> render ${tiny} --no-golden --capture ${RG1_CLI_OUT}/tiny.rg1cap)
set_tests_properties(CliError.Setup_Capture PROPERTIES FIXTURES_SETUP rg1_cli_capture LABELS cli
  ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
foreach(fid functional approx rtl)
  rg1_error_test(Replay_${fid}_UnwritableOut 1 "cannot" replay ${RG1_CLI_OUT}/tiny.rg1cap --fidelity ${fid} --out ${RG1_UNWRITABLE}/x.png)
  set_tests_properties(CliError.Replay_${fid}_UnwritableOut PROPERTIES FIXTURES_REQUIRED rg1_cli_capture)
  # A capture without records means the same in every fidelity (docs/capture.md).
  rg1_error_test(Replay_${fid}_EmptyCapture 1 "the capture holds no accesses; there is nothing to replay"
    replay ${RG1_CLI_DIR}/empty.rg1cap --fidelity ${fid})
endforeach()
rg1_error_test(Replay_approx_UnwritableReport 1 "cannot write" replay ${RG1_CLI_OUT}/tiny.rg1cap --report ${RG1_UNWRITABLE}/r.json)
set_tests_properties(CliError.Replay_approx_UnwritableReport PROPERTIES FIXTURES_REQUIRED rg1_cli_capture)
# The capture debugger (docs/capture.md): a stop with the state printed, hardware differences
# named, a stop the capture does not hold, an old capture, the driver's marks in the dump.
set(cap ${RG1_CLI_OUT}/tiny.rg1cap)
rg1_error_test(Replay_StopAtADrawPrintsTheState 0 "DEPTH_FUNC=LEQUAL" replay ${cap} --stop-at draw:0 --print-state)
rg1_error_test(Replay_OtherHardwareIsNamed 0 "pipes: 1 -> 2" replay ${cap} --pipes 2)
rg1_error_test(Replay_NoSuchDraw 1 "there is no draw 99: the capture marks" replay ${cap} --stop-at draw:99)
rg1_error_test(Dump_ShowsTheDriversMarks 0 "-- draw 0" dump ${cap})
set_tests_properties(CliError.Replay_StopAtADrawPrintsTheState CliError.Replay_OtherHardwareIsNamed
  CliError.Replay_NoSuchDraw CliError.Dump_ShowsTheDriversMarks PROPERTIES FIXTURES_REQUIRED rg1_cli_capture)
# A range trimmed from mid-capture of the 4-frame spin scene (after frame 0's swap to frame 2's;
# on approx to draw 2, mid-frame, where frame 1 is on display) replays to the image the whole
# capture shows there, and its set-up passes the validator.
foreach(range "functional;frame:2" "approx;draw:2")
  list(GET range 0 fid)
  list(GET range 1 to)
  add_test(NAME Replay.TrimRange_${fid}
    COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/replay_trim_range.py $<TARGET_FILE:rg1> ${PROJECT_SOURCE_DIR}/scenes/spin.json
            ${RG1_CLI_OUT}/trim_range_${fid} ${fid} frame:0 ${to})
  set_tests_properties(Replay.TrimRange_${fid} PROPERTIES LABELS cli ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endforeach()
rg1_error_test(Replay_TrimFromNeedsTrim 1 "--trim-from needs --trim FILE" replay ${cap} --trim-from draw:0)
set_tests_properties(CliError.Replay_TrimFromNeedsTrim PROPERTIES FIXTURES_REQUIRED rg1_cli_capture)
rg1_error_test(Replay_OldCaptureVersion 1 "v1.rg1cap: offset 8: capture format version 1" replay ${RG1_CLI_DIR}/v1.rg1cap)
rg1_error_test(Dump_CaptureIsADirectory 1 "the path is a directory, not a regular file" dump ${RG1_CLI_DIR})
rg1_error_test(Dump_NotACapture 1 "not an RG-1 capture (bad magic)" dump ${tiny})

# Memory flat over frames: the peak RSS of two renders that differ only in their frame count
# (tests/cli/memory_per_frame.py prints bytes per frame). Before, every frame was kept: 1.2 MB each.
# rtl only in the plain build: its 125 frames took 234 s under ASan, and the sanitizer run's
# smaller counts would drown in its start-up noise (below); it runs the same frame loop.
set(memory_fids functional approx)
if(NOT RG1_SANITIZE)
  list(APPEND memory_fids rtl)
endif()
foreach(fid ${memory_fids})
  # 120 frames apart in each: start-up RSS varies by about a megabyte between runs (allocator
  # arenas, the SystemC kernel), and by up to 4 MiB under ASan (its quarantine and shadow), which
  # over 60 frames came to 74 kB a frame in one sanitizer run; a kept frame is 1.2 MB.
  set(frames 5 125)
  add_test(NAME CliMemory.RenderHoldsMemoryFlatOverFrames_${fid}
    COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/memory_per_frame.py $<TARGET_FILE:rg1> ${RG1_CLI_DIR}/frames_640x480.json
            ${fid} ${frames} 65536 --no-golden)
  set_tests_properties(CliMemory.RenderHoldsMemoryFlatOverFrames_${fid} PROPERTIES LABELS cli
    ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
endforeach()

# rg1 calibrate end to end: fit on two scenes, check the file and load it (tests/cli/calibrate_fit.py).
add_test(NAME CliCalibrate.FitsZAndColourToTheRtl
  COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/calibrate_fit.py $<TARGET_FILE:rg1> ${RG1_CLI_OUT}/calibrate
          ${PROJECT_SOURCE_DIR}/scenes/spin.json ${PROJECT_SOURCE_DIR}/scenes/aa_edges.json)
set_tests_properties(CliCalibrate.FitsZAndColourToTheRtl PROPERTIES LABELS cli
  ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# 600 frames of the spinning cube and sphere pass --check on every fidelity (docs/stability.md,
# "Spinning scenes under the geometric judge"). rtl takes about 12 CPU seconds for the cube's 600,
# so the suite runs its first 60 and docs/robustness.md the command for all 600. RG1_SPIN_FRAMES
# caps every count under the sanitizers (scripts/test.sh --sanitize).
foreach(sc cube sphere)
  foreach(fid_frames "functional;600" "approx;600" "rtl;60")
    list(GET fid_frames 0 fid)
    list(GET fid_frames 1 frames)
    add_test(NAME CliCheck.Spin600_${sc}_${fid}
      COMMAND ${Python3_EXECUTABLE} ${RG1_CLI_DIR}/check_frames.py $<TARGET_FILE:rg1>
              ${PROJECT_SOURCE_DIR}/tests/scenes/long/spin600_${sc}.json ${frames} --fidelity ${fid})
    set_tests_properties(CliCheck.Spin600_${sc}_${fid} PROPERTIES LABELS cli ENVIRONMENT SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
  endforeach()
endforeach()
