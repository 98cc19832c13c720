# The offscreen arm view: legacy OpenGL through OSMesa (software, no display, no Qt). OSMesa
# comes first and alone: glvnd's libGL/libOpenGL must not be linked (see osmesa_context.h).
add_library(acrl_render STATIC osmesa_context.cc arm_renderer.cc)
target_link_libraries(acrl_render PUBLIC PkgConfig::OSMesa acrl_options acrl_robot)
