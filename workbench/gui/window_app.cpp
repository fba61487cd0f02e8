// The window: GLFW + Dear ImGui's stock GLFW and OpenGL 3 backends on a GLX
// context. The scene is painted by DiskRenderer in an OSMesa context that
// lives on a thread of its own (Mesa crashes when OSMesa and GLX are made
// current in turn on one thread), and its image is uploaded into a texture
// of the window's context. GL calls of the window go through
// glfwGetProcAddress: the gl* symbols this program links are libOSMesa's.
#include <GLFW/glfw3.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <thread>

#include "backends/imgui_impl_glfw.h"
#include "backends/imgui_impl_opengl3.h"
#include "imgui.h"
#include "render/disk_renderer.hpp"
#include "render/gl_context.hpp"
#include "workbench/gui/panels.hpp"
#include "workbench/gui/workbench_app.hpp"

namespace crater::gui {

namespace {

// Runs jobs on one thread that owns the OSMesa context; call() waits for the job.
class GlThread {
 public:
  GlThread() : thread_([this] { loop(); }) {}
  ~GlThread() {
    {
      std::lock_guard lock(m_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void call(const std::function<void()>& job) {
    std::unique_lock lock(m_);
    job_ = &job;
    error_ = nullptr;
    cv_.notify_all();
    cv_.wait(lock, [this] { return job_ == nullptr; });
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void loop() {
    std::unique_lock lock(m_);
    for (;;) {
      cv_.wait(lock, [this] { return quit_ || job_ != nullptr; });
      if (quit_) return;
      try {
        (*job_)();
      } catch (...) {
        error_ = std::current_exception();
      }
      job_ = nullptr;
      cv_.notify_all();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  const std::function<void()>* job_ = nullptr;
  std::exception_ptr error_;
  bool quit_ = false;
  std::thread thread_;
};

// The few GL 1.1 functions the upload needs, from the window's context.
struct WindowGl {
  using GenTextures = void (*)(int, unsigned*);
  using BindTexture = void (*)(unsigned, unsigned);
  using TexParameteri = void (*)(unsigned, unsigned, int);
  using PixelStorei = void (*)(unsigned, int);
  using TexImage2D = void (*)(unsigned, int, int, int, int, int, unsigned, unsigned, const void*);
  using Viewport = void (*)(int, int, int, int);
  using ClearColor = void (*)(float, float, float, float);
  using Clear = void (*)(unsigned);
  GenTextures gen_textures = reinterpret_cast<GenTextures>(glfwGetProcAddress("glGenTextures"));
  BindTexture bind_texture = reinterpret_cast<BindTexture>(glfwGetProcAddress("glBindTexture"));
  TexParameteri tex_parameteri = reinterpret_cast<TexParameteri>(glfwGetProcAddress("glTexParameteri"));
  PixelStorei pixel_storei = reinterpret_cast<PixelStorei>(glfwGetProcAddress("glPixelStorei"));
  TexImage2D tex_image_2d = reinterpret_cast<TexImage2D>(glfwGetProcAddress("glTexImage2D"));
  Viewport viewport = reinterpret_cast<Viewport>(glfwGetProcAddress("glViewport"));
  ClearColor clear_color = reinterpret_cast<ClearColor>(glfwGetProcAddress("glClearColor"));
  Clear clear = reinterpret_cast<Clear>(glfwGetProcAddress("glClear"));
};

constexpr unsigned kTexture2D = 0x0DE1, kMinFilter = 0x2801, kMagFilter = 0x2800, kLinear = 0x2601;
constexpr unsigned kRgba = 0x1908, kUnsignedByte = 0x1401, kUnpackAlignment = 0x0CF5, kColourBit = 0x4000;

class ThreadCanvas : public SceneCanvas {
 public:
  ThreadCanvas(int width, int height, const WindowGl& gl) : gl_(gl) {
    worker_.call([&] {
      context_ = std::make_unique<render::OffscreenContext>(width, height);
      renderer_ = std::make_unique<render::DiskRenderer>(*context_);
    });
    gl_.gen_textures(1, &texture_);
  }
  ~ThreadCanvas() override {
    worker_.call([&] {
      renderer_.reset();
      context_.reset();
    });
  }
  ImTextureID paint(const sim::World& world, const render::Camera& camera,
                    const render::RenderOptions& options) override {
    // The same world, camera and mode as last frame: the image stands.
    const bool same = &world == last_world_ && options.width == image_.width && options.height == image_.height &&
                      options.mode == last_mode_ && camera.x0 == last_camera_.x0 && camera.y0 == last_camera_.y0 &&
                      camera.x1 == last_camera_.x1;
    if (!same) {
      worker_.call([&] {
        image_ = renderer_->render(world, camera, options);
        info_ = renderer_->last_frame();
      });
      gl_.bind_texture(kTexture2D, texture_);
      gl_.tex_parameteri(kTexture2D, kMinFilter, static_cast<int>(kLinear));
      gl_.tex_parameteri(kTexture2D, kMagFilter, static_cast<int>(kLinear));
      gl_.pixel_storei(kUnpackAlignment, 1);
      gl_.tex_image_2d(kTexture2D, 0, static_cast<int>(kRgba), image_.width, image_.height, 0, kRgba, kUnsignedByte,
                       image_.rgba.data());
      last_world_ = &world;
      last_mode_ = options.mode;
      last_camera_ = camera;
    }
    return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_));
  }
  const render::Image& image() const override { return image_; }
  const render::FrameInfo& frame() const override { return info_; }

 private:
  const WindowGl& gl_;
  GlThread worker_;
  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::DiskRenderer> renderer_;
  unsigned texture_ = 0;
  render::Image image_;
  render::FrameInfo info_;
  const sim::World* last_world_ = nullptr;
  render::ColourMode last_mode_{};
  render::Camera last_camera_{};
};

}  // namespace

int run_window(const AppOptions& o) {
  if (!glfwInit()) {
    std::fprintf(stderr, "workbench: cannot initialise GLFW (no display? try --headless or xvfb-run)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "crater workbench", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "workbench: cannot open a %dx%d OpenGL 3.3 window\n", o.width, o.height);
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);  // the frame rate is the simulation's business, not the monitor's
  int code = 0;
  {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330");
    const WindowGl gl;
    {
      // The scene's context is as large as the window: the scene view is smaller.
      ThreadCanvas canvas(o.width, o.height, gl);
      Workbench wb(o.cache_dir, o.history_mb << 20);
      wb.steps_per_frame = o.steps_per_frame;
      UiState ui;
      ui.catalogue = runs::list_recipes(o.recipes_dir, nullptr).value_or(std::vector<runs::RecipeListing>{});
      if (!o.recipe.empty()) {
        wb.open(o.recipe);
        wb.play();
      }
      int frames = 0;
      const auto start = std::chrono::steady_clock::now();
      // The impact's own rates: from the first frame that shows it stepping
      // (the bed's loading and settling left out), frames and steps per second.
      int impact_frames = -1;
      std::uint64_t impact_steps0 = 0;
      auto impact_start = start;
      while (!glfwWindowShouldClose(window) && (o.frames <= 0 || frames < o.frames)) {
        const auto frame_start = std::chrono::steady_clock::now();
        glfwPollEvents();
        wb.tick();
        if (wb.run()) {
          const LiveStatus st = wb.run()->status();
          // Two samples: the run has paced once, so its step count is the impact's.
          if (impact_frames < 0 && st.stage == "impact" && st.impact_samples.size() >= 2 && st.steps > 0) {
            impact_frames = 0;
            impact_steps0 = st.steps;
            impact_start = std::chrono::steady_clock::now();
          } else if (impact_frames >= 0) {
            ++impact_frames;
          }
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        draw_workbench(wb, ui, canvas, std::min(w, o.width), std::min(h, o.height));
        ImGui::Render();
        gl.viewport(0, 0, w, h);
        gl.clear_color(0.10f, 0.10f, 0.12f, 1.0f);
        gl.clear(kColourBit);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        glfwSwapBuffers(window);
        ++frames;
        // The UI asks for no more frames than a screen shows: without a
        // display's vsync (xvfb, software GL) it would spin and take the
        // cores the physics steps on.
        if (o.max_fps > 0) std::this_thread::sleep_until(frame_start + std::chrono::duration<double>(1.0 / o.max_fps));
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::uint64_t steps = wb.run() ? wb.run()->status().steps : 0;
      // The readout's rate is over the last second of stepping (not the bed's loading).
      std::printf("workbench: %d frames in %.2f s (%.1f frames/s); readout %.0f steps/s, %.3g particle-steps/s\n", frames,
                  wall, wall > 0 ? frames / wall : 0.0, wb.steps_per_second(), wb.particle_steps_per_second());
      if (impact_frames > 0) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - impact_start).count();
        std::printf("workbench: during the impact %d frames in %.2f s (%.1f frames/s), %llu steps (%.0f steps/s)\n",
                    impact_frames, t, impact_frames / t, static_cast<unsigned long long>(steps - impact_steps0),
                    static_cast<double>(steps - impact_steps0) / t);
      }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace crater::gui
