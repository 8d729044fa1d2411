# Installs @mcap/core (pinned by package-lock.json) into DEST with `npm ci`: the CTest fixture
# of the MCAP reader test. No npm, or no registry, fails loudly (the test then fails, never skips).
# cmake -DSRC=<tests/mcap_reader> -DDEST=<build dir> -DNPM=<npm> -P npm_ci.cmake
if(NOT NPM OR NOT EXISTS "${NPM}")
  message(FATAL_ERROR "npm not found: install Node.js and npm (scripts/setup.sh) to run the MCAP reader test")
endif()
file(MAKE_DIRECTORY "${DEST}")
file(COPY_FILE "${SRC}/package.json" "${DEST}/package.json" ONLY_IF_DIFFERENT)
file(COPY_FILE "${SRC}/package-lock.json" "${DEST}/package-lock.json" ONLY_IF_DIFFERENT)
file(COPY_FILE "${SRC}/read_mcap.js" "${DEST}/read_mcap.js" ONLY_IF_DIFFERENT)
# npm ci's own record of what it installed: skip a second install of the same lock file.
if(EXISTS "${DEST}/node_modules/.package-lock.json" AND EXISTS "${DEST}/node_modules/@mcap/core/package.json"
   AND NOT "${DEST}/package-lock.json" IS_NEWER_THAN "${DEST}/node_modules/.package-lock.json")
  return()
endif()
execute_process(COMMAND "${NPM}" ci --ignore-scripts --no-audit --no-fund
                WORKING_DIRECTORY "${DEST}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "npm ci of @mcap/core failed (${rc}); is the npm registry reachable?\n${out}\n${err}")
endif()
