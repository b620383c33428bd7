#pragma once
// The Savitsky (1964) planing prediction for a prismatic hull: equilibrium trim, wetted lengths,
// resistance against speed, with optional whisker-spray drag (Savitsky, DeLorme and Datla 2007).
// Two variants: the long form of the issue (friction on the mean bottom velocity with the ITTC
// line plus 0.0004 roughness, the moment equation with small thrust-angle terms), and the worked
// example of Larsson and Eliasson, Principles of Yacht Design (ITTC-1957 friction on the boat
// speed over lambda b^2 / cos beta, the full force balance for N and T). SI units; angles in
// degrees only in SavitskyInput / SavitskyPoint, as at the user interface.
#include <string>
#include <vector>

namespace froude {

enum class SavitskyVariant { long_form, larsson_eliasson };

struct SavitskyInput {
  double beam = 0;           // chine beam b (m)
  double mass = 0;           // kg
  double lcg = 0;            // centre of gravity forward of the transom (m)
  double vcg = 0;            // centre of gravity above the keel (m)
  double deadrise_deg = 0;   // beta
  double thrust_angle_deg = 0; // epsilon, thrust line to the keel
  double thrust_offset = 0;  // f, distance of the thrust line below the centre of gravity (m)
  double rho = 1000;
  double nu = 1e-6;
  double g = 9.81;
  bool spray = false;
  SavitskyVariant variant = SavitskyVariant::long_form;
};

struct SavitskyPoint {
  double speed = 0;          // m/s
  double trim_deg = 0;       // equilibrium trim tau (NaN if none in 0.1-30 deg)
  double lambda = 0;         // mean wetted length / beam
  double keel_length = 0;    // L_K (m)
  double chine_length = 0;   // L_C (m)
  double resistance = 0;     // pressure + friction (N), no spray or air
  double friction = 0;       // D_f (N)
  double spray = 0;          // whisker-spray drag (N), 0 unless requested
  double sinkage = 0;        // keel depth at the transom below the calm water, L_K sin tau (m)
  double cv = 0;             // speed coefficient V / sqrt(g b)
  std::string warning;       // validity range left (trim 2-15 deg, lambda <= 4, Cv 0.6-13), or ""
};

// Throws std::invalid_argument for non-positive beam, mass, speed, rho, nu or g, or a deadrise
// outside (0, 60) degrees.
SavitskyPoint savitsky(const SavitskyInput& in, double speed);

} // namespace froude
