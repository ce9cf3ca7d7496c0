# The viewer (and later the editor) in a real window under Xvfb, driven with xdotool.
add_test(NAME e2e.viewer_controls
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_controls.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR})
# Alone: a busy llvmpipe beside it makes frames slow and input timing loose.
set_tests_properties(e2e.viewer_controls PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# A short soak: 1500 frames headless at 160x90, resident memory growth after the warm-up at most
# 5 % and zero GL errors (docs/reliability.md has the 20,000-frame run).
add_test(NAME e2e.viewer_soak
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_soak.sh $<TARGET_FILE_DIR:tarn-viewer>
          ${PROJECT_SOURCE_DIR} 1500 5)
set_tests_properties(e2e.viewer_soak PROPERTIES TIMEOUT 600)

# The editor: a stroke, save, undo, save, quit; and a SIGKILL in the middle of a save.
if(TARGET tarn-editor)
  add_test(NAME e2e.editor_edit_save
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_edit_save.sh $<TARGET_FILE_DIR:tarn-editor>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_edit_save PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  # Fill to spill (asking at the terrain's edge) and a level drag, saved and undone.
  add_test(NAME e2e.editor_fill_and_level_drag
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_fill_and_level_drag.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_fill_and_level_drag PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  # The camera habits and the dialogs (issue 15): F and a double-click in the surface list frame
  # a surface; the Open dialog's Recent entries open (a gone one: its error line; unsaved work:
  # the question first).
  add_test(NAME e2e.editor_frame_selected
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_frame_selected.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_frame_selected PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  add_test(NAME e2e.editor_open_recent
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_open_recent.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_open_recent PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  # The terrain view (C): contours and slope shading change the viewport, C again restores it.
  add_test(NAME e2e.editor_terrain_view
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_terrain_view.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_terrain_view PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  add_test(NAME e2e.editor_kill_during_save
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_kill_during_save.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_kill_during_save PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  # The two ways of losing work from issue 14: Save As onto another level, and a recovery copy
  # outliving its work (plus the Play scratch folder left behind).
  add_test(NAME e2e.editor_save_as_replace
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_save_as_replace.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_save_as_replace PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  add_test(NAME e2e.editor_export
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_export.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_export PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  # The editor under 45 s of random X input from seed 14 (longer runs by hand: the script's
  # SECONDS and SEED); its end saves and quits with retries, so load cannot fail it. (Out of
  # make test for a while: a menu a random click left open took every key, Ctrl+Q included.)
  add_test(NAME e2e.editor_random_input
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_random_input.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR} 45 14)
  set_tests_properties(e2e.editor_random_input PROPERTIES TIMEOUT 480 RUN_SERIAL TRUE)
  add_test(NAME e2e.editor_normal_exit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_normal_exit.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_normal_exit PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
  # A save into a folder that is not writable says so and offers Save As (as root: run as nobody).
  add_test(NAME e2e.editor_save_not_writable
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_save_not_writable.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.editor_save_not_writable PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
endif()

# A save onto a full disk (an LD_PRELOAD shim injects ENOSPC): one error line, the `*` and the
# old level kept, and the work saved once there is room.
if(TARGET tarn-editor)
  add_library(tarn_full_disk_shim MODULE full_disk_shim.cpp)
  target_link_libraries(tarn_full_disk_shim PRIVATE ${CMAKE_DL_LIBS})
  add_test(NAME e2e.editor_save_full_disk
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/editor_save_full_disk.sh
            $<TARGET_FILE_DIR:tarn-editor> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:tarn_full_disk_shim>)
  set_tests_properties(e2e.editor_save_full_disk PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
  # The viewer's --screenshot and --sequence onto the same full disk: one error line, exit 1,
  # no truncated or 0-byte PNG left (headless, no X server).
  add_test(NAME e2e.viewer_outputs_full_disk
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_outputs_full_disk.sh
            $<TARGET_FILE_DIR:tarn-viewer> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:tarn_full_disk_shim>)
  set_tests_properties(e2e.viewer_outputs_full_disk PROPERTIES TIMEOUT 180)
endif()
