// render_probe --gl egl|osmesa OUT.rgb [WIDTH HEIGHT [CAMERA]]: renders the test world once with
// every overlay and writes the raw top-down RGB bytes. The EGL-vs-OSMesa test runs it once per
// backend, each in its own process (a process uses one GL platform), and compares the bytes.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "render_test_world.h"
#include "twin/render/gl_context.h"
#include "twin/render/scene_renderer.h"

int main(int argc, char** argv) {
  using namespace ddp::twin::render;
  if (argc < 4 || std::string(argv[1]) != "--gl") {
    std::fprintf(stderr, "usage: render_probe --gl egl|osmesa OUT.rgb [WIDTH HEIGHT [CAMERA]]\n");
    return 2;
  }
  try {
    const GlBackend backend = ParseGlBackend(argv[2]);
    auto world = testing::MakeTestWorld();
    RenderOptions options;
    if (argc >= 6) options.size = {std::atoi(argv[4]), std::atoi(argv[5])};
    if (argc >= 7) options.camera = ParseCameraMode(argv[6]);
    GlContext gl(backend);
    SceneRenderer renderer(gl, world->model(), options);
    const OverlayFrame overlay = testing::MakeTestOverlay(world->Ego().pose.x);
    const Image& image = renderer.Render(world->data(), world->time(), &overlay);
    std::ofstream out(argv[3], std::ios::binary);
    out.write(reinterpret_cast<const char*>(image.rgb.data()),
              static_cast<std::streamsize>(image.rgb.size()));
    std::printf("%s\n", gl.description().c_str());
    return out ? 0 : 1;
  } catch (const GlUnavailable& e) {
    std::fprintf(stderr, "render_probe: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_probe: %s\n", e.what());
    return 1;
  }
}
