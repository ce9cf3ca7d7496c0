#pragma once
// Dear ImGui over a GLFW window, drawn with OpenGL: the setup the viewer and the editor share
// (context, the GLFW and OpenGL 3 backends, no imgui.ini, the default font, the dark style),
// and each frame's begin and end. One per window; no other code calls the backends.
//
// Make it after installing the window's own GLFW callbacks: ImGui's GLFW backend chains to the
// callbacks installed before it. The context is ImGui's current one while the layer lives.

struct GLFWwindow;

namespace tarn::imgui_layer {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts a frame: the backends read input and the display size, then ImGui::NewFrame.
  void begin_frame();
  // Ends it: ImGui::Render, and its draw data drawn into the bound framebuffer (the caller
  // binds it and sets the viewport).
  void end_frame();
};

}  // namespace tarn::imgui_layer
