# gwsweep_viz: pictures of grasps and studies as self-contained HTML pages (three.js, Vega-Lite)
# and static SVG (docs/visualisation.md).
#
# The pages inline pinned JavaScript libraries from web/node_modules (web/package-lock.json) and
# the pages' own scripts from web/src/. A build-time tool (tools/embed_files.cpp) turns them into
# a generated .cpp of string literals that web_assets.cpp looks up by name.
set(GWSWEEP_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
# name=path of every embedded library file; web/src/*.js are added below as src/<file>.
set(GWSWEEP_WEB_LIBRARIES
  three/build/three.module.js
  three/build/three.core.js
  three/examples/jsm/controls/OrbitControls.js
  three/LICENSE
  vega/build/vega.min.js
  vega/LICENSE
  vega-lite/build/vega-lite.min.js
  vega-lite/LICENSE
  vega-embed/build/vega-embed.min.js
  vega-embed/LICENSE
  vega-interpreter/build/vega-interpreter.js
  vega-interpreter/LICENSE)
set(embed_args)
set(embed_inputs)
foreach(asset ${GWSWEEP_WEB_LIBRARIES})
  set(file ${GWSWEEP_WEB_DIR}/node_modules/${asset})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "gwsweep_viz: ${file} is missing: run scripts/install-node-deps.sh "
      "(it installs the pinned web libraries of web/package-lock.json), then configure again")
  endif()
  list(APPEND embed_args ${asset}=${file})
  list(APPEND embed_inputs ${file})
endforeach()
file(GLOB GWSWEEP_WEB_SOURCES CONFIGURE_DEPENDS ${GWSWEEP_WEB_DIR}/src/*.js)
foreach(file ${GWSWEEP_WEB_SOURCES})
  get_filename_component(name ${file} NAME)
  list(APPEND embed_args src/${name}=${file})
  list(APPEND embed_inputs ${file})
endforeach()

# The GWS panel (web/src/gws_draw.js) with the parts of three.js it uses, as one minified ES
# module: esbuild (pinned in web/package-lock.json as a devDependency) bundles and tree-shakes
# it, so a page parses about 0.6 MB of three.js instead of its 2.1 MB of module source
# (docs/report.md). Its license comments are kept at the end of the bundle; the pages also carry
# three/LICENSE whole.
set(esbuild ${GWSWEEP_WEB_DIR}/node_modules/esbuild/bin/esbuild)
if(NOT EXISTS ${esbuild})
  message(FATAL_ERROR "gwsweep_viz: ${esbuild} is missing: run scripts/install-node-deps.sh "
    "(it installs the pinned web tools of web/package-lock.json), then configure again")
endif()
set(gws_draw_bundle ${CMAKE_CURRENT_BINARY_DIR}/web/gws_draw.bundle.js)
add_custom_command(OUTPUT ${gws_draw_bundle}
  COMMAND ${esbuild} ${GWSWEEP_WEB_DIR}/src/gws_draw.js --bundle --format=esm --minify
    --target=es2022 --legal-comments=eof --log-level=warning --outfile=${gws_draw_bundle}
  DEPENDS ${GWSWEEP_WEB_DIR}/src/gws_draw.js ${GWSWEEP_WEB_DIR}/package-lock.json
    ${GWSWEEP_WEB_DIR}/node_modules/three/build/three.core.js
    ${GWSWEEP_WEB_DIR}/node_modules/three/build/three.module.js
    ${GWSWEEP_WEB_DIR}/node_modules/three/examples/jsm/controls/OrbitControls.js
  COMMENT "Bundling the GWS panel with three.js (esbuild)"
  VERBATIM)
list(APPEND embed_args bundle/gws_draw.js=${gws_draw_bundle})
list(APPEND embed_inputs ${gws_draw_bundle})

add_executable(gwsweep_embed_files tools/embed_files.cpp)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
add_custom_command(OUTPUT ${embedded_cpp}
  COMMAND gwsweep_embed_files ${embedded_cpp} ${embed_args}
  DEPENDS gwsweep_embed_files ${embed_inputs}
  COMMENT "Embedding the web libraries and page scripts (web/) into gwsweep_viz"
  VERBATIM)

file(GLOB GWSWEEP_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_viz STATIC ${GWSWEEP_VIZ_SOURCES} ${embedded_cpp})
gwsweep_expose_headers(gwsweep_viz viz)
target_link_libraries(gwsweep_viz PUBLIC gwsweep_engine gwsweep_jobs gwsweep_stats gwsweep_parquet
  gwsweep_table)
