# Quick paper reproduction against golden key numbers: scripts/reproduce_paper.sh --quick.
ehlb_add_script_test(Paper.QuickRegression
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_quick_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paper_quick
  LABELS regression
  TIMEOUT 900
  SERIAL)
