# render/: OpenGL drawing of simulation snapshots, OSMesa offscreen context, PNG writer.
# (Owned by the renderer work; defines fragsim_render.)
add_library(fragsim_render INTERFACE)
