# The gallery's 3D viewer: viewer.js and three.js (installed from npm by `npm ci` here, as
# tools/deps.sh does) bundled by esbuild into one classic script, share/factstudio/viewer.js,
# which `figures` and `watch` copy beside their pages so that they work offline.
set(FACT_ESBUILD ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${FACT_ESBUILD})
  message(FATAL_ERROR "The 3D viewer's packages are not installed: run `npm ci --prefix ${CMAKE_CURRENT_SOURCE_DIR}` "
                      "(tools/deps.sh does it, with the Debian packages).")
endif()
set(FACT_VIEWER ${PROJECT_BINARY_DIR}/share/factstudio/viewer.js)
add_custom_command(OUTPUT ${FACT_VIEWER}
                   COMMAND ${FACT_ESBUILD} ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js --bundle --format=iife --minify --legal-comments=eof
                           --target=es2020 --log-level=warning --outfile=${FACT_VIEWER}
                   DEPENDS viewer.js actuation.js package-lock.json
                   COMMENT "Bundling the 3D viewer with three.js")
add_custom_target(factstudio_viewer ALL DEPENDS ${FACT_VIEWER})
