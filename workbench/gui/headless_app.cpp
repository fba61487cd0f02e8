// The headless workbench: ONE OSMesa GL 3.3 core context for the scene
// (render::DiskRenderer) and the panels (OsmesaImguiRenderer); ImGuiIO is fed
// by the script (display size, time step, mouse), and the framebuffer is
// read back to PNG.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "imgui.h"
#include "render/disk_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "workbench/gui/imgui_osmesa_renderer.hpp"
#include "workbench/gui/panels.hpp"
#include "workbench/gui/script.hpp"
#include "workbench/gui/workbench_app.hpp"

namespace crater::gui {

namespace {

// The scene in the shared context: DiskRenderer draws at the bottom-left of
// the framebuffer and reads back; the image becomes a texture; the panels
// are drawn afterwards over a cleared framebuffer.
class SharedContextCanvas : public SceneCanvas {
 public:
  explicit SharedContextCanvas(render::OffscreenContext& gl) : renderer_(gl) { glGenTextures(1, &texture_); }
  ~SharedContextCanvas() override { glDeleteTextures(1, &texture_); }
  ImTextureID paint(const sim::World& world, const render::Camera& camera,
                    const render::RenderOptions& options) override {
    image_ = renderer_.render(world, camera, options);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, image_.width, image_.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image_.rgba.data());
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_));
  }
  const render::Image& image() const override { return image_; }
  const render::FrameInfo& frame() const override { return renderer_.last_frame(); }

 private:
  render::DiskRenderer renderer_;
  GLuint texture_ = 0;
  render::Image image_;
};

class HeadlessDriver : public ScriptHost {
 public:
  HeadlessDriver(const AppOptions& o)
      : options_(o), gl_(o.width, o.height), canvas_(gl_), wb_(o.cache_dir, o.history_mb << 20) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // a script's run must not depend on a saved layout
    io.DisplaySize = ImVec2(static_cast<float>(o.width), static_cast<float>(o.height));
    io.Fonts->AddFontDefault();
    ui_renderer_ = std::make_unique<OsmesaImguiRenderer>();
    ui_.catalogue = runs::list_recipes(o.recipes_dir, nullptr).value_or(std::vector<runs::RecipeListing>{});
  }
  ~HeadlessDriver() override {
    ui_renderer_.reset();
    ImGui::DestroyContext();
  }

  Workbench& workbench() override { return wb_; }
  UiState& ui() override { return ui_; }
  void frame() override {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 30.0f;
    io.MousePos = mouse_;
    io.MouseDown[0] = mouse_down_;
    wb_.tick();
    wb_.wait_for_grant();  // a script's frames do not depend on the machine's load
    ImGui::NewFrame();
    layout_ = draw_workbench(wb_, ui_, canvas_, options_.width, options_.height);
    ImGui::Render();
    ui_renderer_->render(ImGui::GetDrawData(), options_.width, options_.height);
  }
  void click(float x, float y) override {
    mouse_ = ImVec2(x, y);
    mouse_down_ = false;
    frame();  // hover first, as a real mouse arrives
    mouse_down_ = true;
    frame();
    mouse_down_ = false;
    frame();
  }
  void scroll(float x, float y, float wheel) override {
    mouse_ = ImVec2(x, y);
    frame();
    ImGui::GetIO().MouseWheel = wheel;
    frame();
  }
  void mouse(float x, float y, bool down) override {
    mouse_ = ImVec2(x, y);
    mouse_down_ = down;
    frame();
  }
  const UiLayout& layout() const override { return layout_; }
  void screenshot(const std::string& path) override {
    frame();
    render::write_png(path, gl_.read_back(options_.width, options_.height));
    write_layout(layout_, path + ".layout.json");
  }

 private:
  AppOptions options_;
  render::OffscreenContext gl_;
  SharedContextCanvas canvas_;
  Workbench wb_;
  UiState ui_;
  UiLayout layout_;
  std::unique_ptr<OsmesaImguiRenderer> ui_renderer_;
  ImVec2 mouse_{-1, -1};
  bool mouse_down_ = false;
};

}  // namespace

int run_headless(const AppOptions& o) {
  HeadlessDriver driver(o);
  driver.workbench().steps_per_frame = o.steps_per_frame;
  if (!o.recipe.empty()) driver.workbench().open(o.recipe);
  if (!o.script.empty()) run_script_file(o.script, driver);
  driver.frame();
  if (!o.screenshot.empty()) driver.screenshot(o.screenshot);
  return 0;
}

}  // namespace crater::gui
