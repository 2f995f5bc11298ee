# The viewer of `fae view` (docs/viewer.md): web/viewer/main.js bundled with three.js (npm, pinned
# in web/package-lock.json, installed by .ci/install-deps) by esbuild into one classic script, so
# that the folder opens offline from file:// (no CDN, no module loading). Built into
# ${CMAKE_BINARY_DIR}/viewer, where `fae view` takes it from.
set(FAE_VIEWER_DIR ${CMAKE_BINARY_DIR}/viewer PARENT_SCOPE)
set(esbuild ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild/package.json)
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE OR NOT EXISTS ${esbuild} OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three)
  message(WARNING "web/node_modules (npm ci) or node missing: the viewer is not built, `fae view` will say so; "
                  "run .ci/install-deps")
  return()
endif()
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/viewer/viewer.js ${CMAKE_BINARY_DIR}/viewer/index.html
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/bundle-viewer.mjs ${CMAKE_BINARY_DIR}/viewer/viewer.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/viewer/index.html ${CMAKE_BINARY_DIR}/viewer/index.html
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/main.js ${CMAKE_CURRENT_SOURCE_DIR}/viewer/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/tools/bundle-viewer.mjs
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling the viewer (three.js + web/viewer/main.js)")
add_custom_target(fae_viewer ALL DEPENDS ${CMAKE_BINARY_DIR}/viewer/viewer.js ${CMAKE_BINARY_DIR}/viewer/index.html)
