// Published bed-load transport laws, in the Einstein number q* = q_s / (sqrt(R g d) d) against the
// Shields number theta (R = rho_s / rho_f - 1, q_s the volume rate per unit width).
#pragma once

namespace pf::diag {

// q* of a volume rate per unit width q_s (m^2/s) of grains of diameter d (m).
double einstein_number(double q_s_m2_s, double particle_density_kg_m3, double fluid_density_kg_m3,
                       double gravity_m_s2, double diameter_m);

// Meyer-Peter & Mueller (1948): q* = 8 (theta - 0.047)^1.5, 0 below the threshold.
double meyer_peter_mueller(double shields_number);

// Wong & Parker (2006), their re-analysis of the same flume data without the form-drag
// correction: q* = 3.97 (theta - 0.0495)^1.5, 0 below the threshold.
double wong_parker(double shields_number);

}  // namespace pf::diag
