# fragsim-gui: the Dear ImGui desktop app (GLFW + OpenGL 3). Owned by the GUI work.
