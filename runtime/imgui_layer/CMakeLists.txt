# Dear ImGui over a GLFW window with OpenGL rendering: the one setup tarn-viewer and tarn-editor
# share. The only user of the ImGui backends.
add_library(tarn_imgui_layer STATIC imgui_layer.cpp)
target_include_directories(tarn_imgui_layer PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(tarn_imgui_layer PUBLIC imgui_backends PRIVATE PkgConfig::EPOXY tarn_warnings)
