# mtac::view: replay pages of recorded trials (mtac view, the report's replays and filmstrips):
# the trial's data computed with mtac's kinematics, and one self-contained HTML page embedding
# three.js (web/node_modules, pinned by web/package-lock.json) and web/replay.js.
add_library(mtac_view STATIC
  replay.cc
  headless_browser.cc
  play_replay.cc
  replay_page.cc
  web_assets.cc)
target_link_libraries(mtac_view PUBLIC mtac_core mtac_terrain mtac_sim mtac_env mtac_eval mtac_hrl)
set(MTAC_WEB_DIR ${CMAKE_SOURCE_DIR}/web)
set(MTAC_THREE_JS ${MTAC_WEB_DIR}/node_modules/three/build/three.module.min.js)
set(MTAC_THREE_LICENSE ${MTAC_WEB_DIR}/node_modules/three/LICENSE)
set(view_assets ${MTAC_WEB_DIR}/replay.js)
if(EXISTS ${MTAC_THREE_JS} AND EXISTS ${MTAC_THREE_LICENSE})
  set(have_three 1)
  list(APPEND view_assets ${MTAC_THREE_JS} ${MTAC_THREE_LICENSE})
else()
  set(have_three 0)
  message(WARNING "three.js not found (${MTAC_THREE_JS}): mtac view and the report's replays "
                  "are disabled; run scripts/install_web_deps.sh and configure again")
endif()
set_source_files_properties(web_assets.cc PROPERTIES
  OBJECT_DEPENDS "${view_assets}"
  COMPILE_DEFINITIONS "MTAC_HAVE_THREE_JS=${have_three};MTAC_REPLAY_JS_PATH=\"${MTAC_WEB_DIR}/replay.js\";MTAC_THREE_JS_PATH=\"${MTAC_THREE_JS}\";MTAC_THREE_LICENSE_PATH=\"${MTAC_THREE_LICENSE}\"")
mtac_warnings(mtac_view)
