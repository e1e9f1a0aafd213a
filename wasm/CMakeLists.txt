# The WebAssembly module: dualarm.mjs, an ES module with the wasm binary inside, for browsers,
# workers and Node. The page loads it from /wasm/dualarm.mjs; tests/node imports it.
add_executable(dualarm_wasm bindings.cpp)
set_target_properties(dualarm_wasm PROPERTIES OUTPUT_NAME dualarm SUFFIX ".mjs")
target_link_libraries(dualarm_wasm PRIVATE dualarm_core dualarm_warnings)

set(DUALARM_WASM_SHIM "${CMAKE_CURRENT_SOURCE_DIR}/node_shim.js")
set(DUALARM_WASM_POST "${CMAKE_CURRENT_SOURCE_DIR}/dualarm_post.js")
target_link_options(dualarm_wasm PRIVATE
  --bind
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createDualarm
  -sENVIRONMENT=web,worker,node
  # Node 20's global fetch breaks 3.1.6's loading of a separate .wasm file.
  -sSINGLE_FILE=1
  # A cap, so that running out of memory is a bad_alloc the bindings report, not a frozen tab.
  -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=1GB
  # No eval: the page runs under a Content-Security-Policy without 'unsafe-eval'.
  -sDYNAMIC_EXECUTION=0
  # A library must not install process-wide handlers in the host's Node process.
  -sNODEJS_CATCH_EXIT=0
  -sNODEJS_CATCH_REJECTION=0
  "SHELL:--extern-pre-js ${DUALARM_WASM_SHIM}"
  "SHELL:--post-js ${DUALARM_WASM_POST}"
)
set_property(TARGET dualarm_wasm APPEND PROPERTY LINK_DEPENDS "${DUALARM_WASM_SHIM}"
                                                              "${DUALARM_WASM_POST}")
