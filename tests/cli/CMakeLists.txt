# main turns every exception into one line on stderr and exit code 2; here a filesystem error
# (a run directory that cannot be created), which once ended in std::terminate.
add_test(NAME cli.FilesystemErrorIsOneLineAndExitCodeTwo
         COMMAND sh -c "$<TARGET_FILE:lagea> train --task reach --steps 10 --run-dir /proc/lagea_denied 2>\"$0\"; rc=$?; cat \"$0\"; test $rc -eq 2 && test $(wc -l < \"$0\") -eq 1 && grep -q '^lagea: error: ' \"$0\""
         ${CMAKE_CURRENT_BINARY_DIR}/filesystem_error.txt)

add_test(NAME cli.StopSignalsCheckpointAndExitThree
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/stop_signal_test)

# --json answers on failure too: the error as the last line of stdout, besides stderr's line.
add_test(NAME cli.JsonFailureIsAnOkFalseObject
         COMMAND sh -c "$<TARGET_FILE:lagea> reflect --task rech --json >\"$0\" 2>/dev/null; rc=$?; cat \"$0\"; test $rc -eq 2 && python3 -c 'import json,sys; j=json.loads(open(sys.argv[1]).read().splitlines()[-1]); assert j[\"ok\"] is False and \"rech\" in j[\"error\"], j' \"$0\""
         ${CMAKE_CURRENT_BINARY_DIR}/json_failure.txt)

# Fetch through the CLI: listing, expert rollouts, a goal-image sheet, a short lagea training.
add_test(NAME cli.FetchTasksRunThroughEveryCommand
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fetch_cli_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/fetch_cli_test)

# fit-encoder writes a module and its metadata; probe-encoder and train load it as fitted:FILE.
add_test(NAME cli.FittedEncoderIsWrittenLoadedAndLabelled
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fit_encoder_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/fit_encoder_test)

# A VLM server that never answers: one Ctrl-C ends the run in delivery.stop_drain_s (exit 3), a
# second one a second later at once (exit 130).
add_test(NAME cli.HungVlmServerDoesNotHoldCtrlC
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hung_vlm_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/hung_vlm_test)

# A mistyped subcommand is one line, exit 2, with the nearest name (not CLI11's exit code 109).
add_test(NAME cli.MistypedSubcommandSuggestsTheNearest
         COMMAND sh -c "$<TARGET_FILE:lagea> trian 2>\"$0\"; rc=$?; cat \"$0\"; test $rc -eq 2 && test $(wc -l < \"$0\") -eq 1 && grep -q \"did you mean 'train'\" \"$0\""
         ${CMAKE_CURRENT_BINARY_DIR}/mistyped_subcommand.txt)

# The Slurm launcher against a real single-node Slurm that the script starts and stops (skipped
# where it cannot: not root, or slurm-wlm/munge not installed; .ci/run installs them).
add_test(NAME cli.SlurmSweepRequeuesAPreemptedRunThatEndsAsAnUninterruptedOne
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/slurm_sweep_test)
set_tests_properties(cli.SlurmSweepRequeuesAPreemptedRunThatEndsAsAnUninterruptedOne
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)

# A run directory's event files read back by an independent parser (Debian's protoc and
# python3-protobuf on the same .proto; Debian's own python3, which has the package, not one
# earlier on PATH), across a --resume; then its figures: curves at the end of training, episode
# cards during training and from `lagea episode-card`.
find_program(LAGEA_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME cli.EventFilesReadBackIndependentlyAcrossAResumeAndFiguresDrawn
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/event_file_test.sh $<TARGET_FILE:lagea>
                 ${LAGEA_DEBIAN_PYTHON} ${Protobuf_PROTOC_EXECUTABLE}
                 ${CMAKE_SOURCE_DIR}/src/experiments ${CMAKE_BINARY_DIR}/test-tmp/event_file_test)
set_tests_properties(cli.EventFilesReadBackIndependentlyAcrossAResumeAndFiguresDrawn
                     PROPERTIES TIMEOUT 300)

# Each filesystem problem of a run directory gets its own one-line message naming the path and
# what was expected, before anything is written (docs/failures.md). The read-only cases are
# skipped where they cannot be made (root without chattr +i).
add_test(NAME cli.RunDirThatIsAFileOrUnderAFileIsRefusedNamingIt
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/filesystem_errors_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/filesystem_errors_files files)
add_test(NAME cli.ReadOnlyRunDirsAreRefusedBeforeAnythingIsWritten
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/filesystem_errors_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/filesystem_errors_readonly readonly)
set_tests_properties(cli.ReadOnlyRunDirsAreRefusedBeforeAnythingIsWritten
                     PROPERTIES SKIP_RETURN_CODE 77)

# kill -9 at seeded moments (a random one, during a checkpoint write, before the first
# checkpoint) of sac and lagea runs, each resumed to the end and compared with an uninterrupted
# run: three trials of scripts/crash_campaign.sh with tiny networks (docs/failures.md has the
# 20-trial campaign's result).
add_test(NAME cli.KilledRunsResumeToTheUninterruptedResult
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/crash_campaign.sh --trials 3 --steps 1000
                 --work ${CMAKE_BINARY_DIR}/test-tmp/crash_campaign
                 --set train.checkpoint_every=400 --set frames.size=16
                 --set image_encoder.pixels.preprocess.size=8 --set text_encoder.hash.dim=192
                 --set sac.hidden=32 --set sac.batch_size=32 --set replay.capacity=4000
                 --set shaping.heads.hidden=32 --set shaping.heads.out=16
                 --set shaping.ranking.store_capacity=2000 --set shaping.ranking.sample=32)
set_tests_properties(cli.KilledRunsResumeToTheUninterruptedResult
                     PROPERTIES ENVIRONMENT LAGEA=$<TARGET_FILE:lagea> TIMEOUT 180)

# `lagea report` on a real tiny sweep (sac and lagea on reach, two seeds of 600 steps): the
# sweep's results.md is the report's table part; every section, the provenance and the
# self-contained HTML page are checked.
add_test(NAME cli.ReportOfATinySweepHasEverySectionAndEmbedsItsFigures
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/report_test)
set_tests_properties(cli.ReportOfATinySweepHasEverySectionAndEmbedsItsFigures
                     PROPERTIES TIMEOUT 300)

# `lagea experiment list` and `run`: a tiny two-arm spec through the sweep engine and the report.
add_test(NAME cli.ExperimentRunsEachArmAsASweepAndReportsThemByArm
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiment_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_BINARY_DIR}/test-tmp/experiment_test)
set_tests_properties(cli.ExperimentRunsEachArmAsASweepAndReportsThemByArm PROPERTIES TIMEOUT 300)

# Every spec in experiments/ end to end at a tiny budget (one task, one seed, 150 steps), the
# external-model specs refused without their parameters and then run against a loopback
# OpenAI-compatible server; each experiment's report is built and checked.
add_test(NAME cli.EverySpecRunsEndToEndAtATinyBudgetAndIsReported
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/every_spec_test.sh $<TARGET_FILE:lagea>
                 ${CMAKE_SOURCE_DIR}/experiments ${CMAKE_BINARY_DIR}/test-tmp/every_spec_test)
set_tests_properties(cli.EverySpecRunsEndToEndAtATinyBudgetAndIsReported PROPERTIES TIMEOUT 300)

# The README's learning-benchmark tables are `lagea report` of the committed results CSV.
add_test(NAME cli.ReadmeResultsAreTheReportOfTheCommittedCsv
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/readme_results.sh --check)
set_tests_properties(cli.ReadmeResultsAreTheReportOfTheCommittedCsv
                     PROPERTIES ENVIRONMENT LAGEA=$<TARGET_FILE:lagea>)
# The paper row's committed report is `lagea report` of its committed run files.
add_test(NAME cli.PaperRowReportIsTheReportOfTheCommittedRuns
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/run_results.sh --check
                 ${CMAKE_SOURCE_DIR}/docs/results/paper-row)
set_tests_properties(cli.PaperRowReportIsTheReportOfTheCommittedRuns
                     PROPERTIES ENVIRONMENT LAGEA=$<TARGET_FILE:lagea>)
