#include "solver/search/Relocate.h"

namespace ails::solver {

void applyRelocate(MoveContext& c, int u, int after, int route) {
  WorkingSolution& s = c.solution();
  s.remove(u);
  s.insertAfter(u, route, after);
}

}  // namespace ails::solver
