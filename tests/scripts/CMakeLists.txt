# Tests of the scripts in scripts/ (synthetic inputs or short real runs) and of the repository's text.
# scripts/ehl_validate_report.py lists solves that failed to run (synthetic input, no solver).
ehlb_add_script_test(Scripts.ValidateReportFailedSolves
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_report_test.sh ${CMAKE_CURRENT_BINARY_DIR}/validate_report
  LABELS unit
  TIMEOUT 60)
# scripts/refit_damping.py reproduces the C++ fit of a short real run and recovers a known C from a synthetic
# spring-damper history with both springs.
ehlb_add_script_test(Scripts.RefitDampingRecoversC
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/refit_damping_test.sh $<TARGET_FILE:ehl_tables> ${CMAKE_CURRENT_BINARY_DIR}/refit_damping
  LABELS unit
  TIMEOUT 120)
# README.md is a front page (<= 250 lines) linking every docs/ page; no link of README.md or docs/ is broken.
ehlb_add_script_test(Docs.FrontPageAndLinks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.sh ${PROJECT_SOURCE_DIR}
  LABELS unit
  TIMEOUT 60)
# No tracked file cites issue, item or rule numbers or a notes file outside the
# repository (git grep; grep -r when the source tree is not a git checkout).
ehlb_add_script_test(Scripts.NoProcessWords
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process_words_test.sh ${CMAKE_SOURCE_DIR}
  LABELS unit
  TIMEOUT 60)
