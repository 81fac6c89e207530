# twin/render/: off-screen frames of the twin (MuJoCo's renderer on a headless GL context),
# overlays, MP4 / PNG sinks and contact sheets. rendering.md has the measured facts.
#
# GL comes from one of two plugins loaded at run time (gl_context.cc): libddplan_gl_egl.so
# links libEGL, libddplan_gl_osmesa.so links libOSMesa. ddplan_render links neither, so one
# binary offers both backends without ever linking both (MuJoCo's GL loader takes EGL when it
# finds it and then fails on an OSMesa context), and a run that renders nothing loads no GL.
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# text: FreeType rasterises DejaVu (fonts-dejavu-core) into the frames (twin/render/text.h)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)

add_library(ddplan_render STATIC
  camera_rig.cc clip_recorder.cc contact_sheet.cc frame_clock.cc
  gl_context.cc hud.cc image.cc inset_figure.cc mp4_encoder.cc overlay_frame.cc png_io.cc
  panel_video.cc render_options.cc scene_markers.cc scene_renderer.cc speed_trace.cc st_inset.cc
  subprocess.cc text.cc text_layer.cc)
target_include_directories(ddplan_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_render
  PUBLIC mujoco::mujoco
  PRIVATE PNG::PNG PkgConfig::FREETYPE ${CMAKE_DL_LIBS} ddplan_warnings)
# the build tree's plugin folder, for binaries that do not sit in <prefix>/bin; on the one file
# that reads it, so the other objects do not depend on where the build lies (ccache shares them
# between clones)
set_source_files_properties(gl_context.cc PROPERTIES
  COMPILE_DEFINITIONS DDPLAN_GL_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")

foreach(backend egl osmesa)
  add_library(ddplan_gl_${backend} MODULE ${backend}_plugin.cc)
  target_include_directories(ddplan_gl_${backend} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(ddplan_gl_${backend} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(ddplan_gl_${backend} PRIVATE ddplan_warnings)
  # whatever links ddplan_render can load its plugins
  add_dependencies(ddplan_render ddplan_gl_${backend})
endforeach()
target_link_libraries(ddplan_gl_egl PRIVATE OpenGL::EGL)
target_link_libraries(ddplan_gl_osmesa PRIVATE PkgConfig::OSMESA)
