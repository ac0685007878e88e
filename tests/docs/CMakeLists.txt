# The documentation's commands: every "$ " line of the ```console blocks in README.md and docs/*.md
# runs with the built command, each file's in a fresh $OUT (tests/docs/run_console_blocks.py).
if(NOT EXISTS /usr/bin/python3)
  message(STATUS "Sightline docs test: off (no /usr/bin/python3)")
  return()
endif()
add_test(NAME Docs.EveryConsoleBlockRuns
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_console_blocks.py
          --sightline $<TARGET_FILE:sightline> --root ${PROJECT_SOURCE_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.EveryConsoleBlockRuns PROPERTIES LABELS docs TIMEOUT 600
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
