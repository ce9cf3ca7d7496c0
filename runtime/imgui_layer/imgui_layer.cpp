#include "imgui_layer/imgui_layer.h"

#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

namespace tarn::imgui_layer {

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  // Window positions are the apps' layout, never a file left in the working folder.
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
  // The GLSL version of the GL 4.5 core contexts gl::Window makes.
  ImGui_ImplOpenGL3_Init("#version 450 core");
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::end_frame() {
  ImGui::Render();
  // The backend saves the bound program and binds it again after drawing. A program left bound
  // by a renderer destroyed since (a level opened in its place) is only flagged for deletion;
  // ImGui's own program unbinds it, which deletes it, and binding its name again is then
  // GL_INVALID_VALUE. Nothing of the apps' is bound across frames, so unbind it here.
  glUseProgram(0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace tarn::imgui_layer
