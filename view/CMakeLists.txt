# The page of `multigoal view`: the C++ that computes what it draws, and the three.js viewer
# (web/, from npm with its lock file: scripts/setup-deps runs npm ci) bundled by esbuild into
# one script that the page inlines.
find_package(nlohmann_json REQUIRED)
option(MULTIGOAL_VIEWER "Bundle the 3D page's viewer (needs node and npm ci in view/web)" ON)
set(viewer_js "${CMAKE_CURRENT_BINARY_DIR}/viewer.js")
set(esbuild "${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/.bin/esbuild")
set(MULTIGOAL_VIEWER_BUILT OFF PARENT_SCOPE)
if(MULTIGOAL_VIEWER)
  find_program(MULTIGOAL_NODE node)
  if(NOT MULTIGOAL_NODE OR NOT EXISTS "${esbuild}")
    message(FATAL_ERROR "view/web/node_modules or node is missing: run scripts/setup-deps "
                        "(it runs npm ci there), or configure with -DMULTIGOAL_VIEWER=OFF "
                        "(then `multigoal view` says its viewer script was not built)")
  endif()
  add_custom_command(
    OUTPUT "${viewer_js}"
    COMMAND "${esbuild}" "${CMAKE_CURRENT_SOURCE_DIR}/web/src/viewer.js" --bundle --minify
            --format=iife --legal-comments=none --log-level=warning "--outfile=${viewer_js}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/web/src/viewer.js"
            "${CMAKE_CURRENT_SOURCE_DIR}/web/package-lock.json"
    COMMENT "Bundling the viewer (three.js) with esbuild")
  add_custom_target(multigoal_viewer_js ALL DEPENDS "${viewer_js}")
  install(FILES "${viewer_js}" DESTINATION "${MULTIGOAL_INSTALL_DATA_SUBDIR}/view")
  set(MULTIGOAL_VIEWER_BUILT ON PARENT_SCOPE)
endif()

multigoal_add_library(view
  SOURCES src/view_page.cpp
  PUBLIC_DEPS multigoal::tasks multigoal::trajectory
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(multigoal_view PRIVATE
  MULTIGOAL_VIEWER_BUILD_JS="${viewer_js}")
if(TARGET multigoal_viewer_js)
  add_dependencies(multigoal_view multigoal_viewer_js)
endif()
