// Placeholder until the renderer lands (issue: offscreen renderer).
#include "app/render_command.h"

#include <cstdio>

namespace fragsim {

int render_command(const RenderArgs&) {
  std::fprintf(stderr, "error: fragsim render is not built yet\n");
  return 1;
}

int figures_command(const FiguresArgs&) {
  std::fprintf(stderr, "error: fragsim figures is not built yet\n");
  return 1;
}

}  // namespace fragsim
