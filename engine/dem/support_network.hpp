// The static force network of a deposit: which two disks cradle each disk and with what
// contact forces, so that a new disk is kept only where every disk it loads, down to the floor,
// can still be held by its cradle with Coulomb friction (bed_deposition.cpp). Stable one by one
// is not stable together: without the check a disk left nearly on top of one support is pushed
// over it by the disks that land on it later, and the column it carries topples once the DEM
// loads the contacts (docs/method.md section 10).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace pf::dem {

// The two contact forces f_i = N_i n_i + T_i t_i (t_i = n_i turned by +90 degrees, n_i from
// the contact into the disk) that hold a disk of radius r against a support force S and a
// moment M about its centre: f_1 + f_2 = S, T_1 + T_2 = M / r (a contact at -r n_i turns the
// disk by -r T_i), with N_i >= 0 and |T_i| <= mu N_i; of those, the one that shares the
// friction most evenly. Empty when none exists: the disk tips or slides out of its cradle.
struct CradleForces {
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Vector2d second = Eigen::Vector2d::Zero();
};
std::optional<CradleForces> cradle_forces(const Eigen::Vector2d& first_normal,
                                          const Eigen::Vector2d& second_normal,
                                          const Eigen::Vector2d& support_force,
                                          double moment_over_radius, double friction);

class SupportNetwork {
 public:
  explicit SupportNetwork(double friction) : friction_(friction) {}

  // The next disk (disks are added in deposition order), resting on the floor, against a wall
  // or in a wedge: it carries its load away and is not checked.
  void add_fixed();
  // The next disk, cradled by disks `first` and `second` (both added earlier), with the contact
  // normals from each of them into it; weight in any unit common to all disks. A disk that
  // fits nowhere is added all the same, and the disks it overloads keep their last forces.
  void add_cradled(int first, const Eigen::Vector2d& first_normal, int second,
                   const Eigen::Vector2d& second_normal, double weight);

  // Whether such a disk leaves every disk below it held by its cradle.
  bool fits(int first, const Eigen::Vector2d& first_normal, int second,
            const Eigen::Vector2d& second_normal, double weight);

 private:
  struct Cradle {
    int support[2] = {-1, -1};  // -1: not cradled (floor, wall, wedge)
    Eigen::Vector2d normal[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    Eigen::Vector2d load = Eigen::Vector2d::Zero();  // what the supports must push: S
    double moment = 0.0;                             // M / r from the disks above
    CradleForces forces;
  };
  struct Change {
    int disk;
    Eigen::Vector2d load;
    double moment;
    CradleForces forces;
  };

  static Cradle new_cradle(int first, const Eigen::Vector2d& first_normal, int second,
                           const Eigen::Vector2d& second_normal, double weight);
  // The changes that a new disk causes, disk by disk down the network, in `changes_`; false if
  // a disk could no longer be held (then, when asked to stop, the changes are incomplete).
  bool propagate(Cradle& added, bool stop_when_unstable);

  double friction_;
  std::vector<Cradle> cradles_;
  // Per disk, scratch, zero between calls: the force and moment newly pushed onto it.
  std::vector<Eigen::Vector2d> pending_force_;
  std::vector<double> pending_moment_;
  std::vector<char> queued_;
  std::vector<int> touched_;
  std::vector<Change> changes_;
};

}  // namespace pf::dem
