#pragma once
// AILS-II's parameters with the paper's defaults.

namespace ails::solver {

struct AilsParams {
  int varphi = 40;        // granular neighbourhood: nearest customers tried by moves and insertion
  int knnSize = 100;      // length of the stored neighbour lists (concentric ruin reads this far)
  int gamma = 30;         // iterations between omega and eta updates; window of the dynamic means
  double dMin = 15;       // final reference distance between reference and local optimum
  double dMax = 30;       // initial reference distance (also the initial omega)
  double etaMin = 0.01;   // final acceptance-threshold weight
  double etaMax = 1.0;    // initial acceptance-threshold weight
  double epsilon = 0.01;  // a new best must improve by more than this
};

}  // namespace ails::solver
