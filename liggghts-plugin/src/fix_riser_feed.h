#pragma once
// fix ID group riser/feed outlet Y_OUT feed Y_LO Y_HI [xrange X_LO X_HI] [zrange Z_LO Z_HI]
//     [velocity VX VY VZ] [every N] [file NAME] [area A] [attempts K] [seed S]
//
// Riser particle feed (DESIGN §1.5 "what leaves at the top is fed back at the bottom"): every
// N steps, particles of the group whose centre is above y = Y_OUT are removed and queued;
// queued particles are put back, same tag, type, size, mass and group, at random
// non-overlapping positions in the feed band Y_LO..Y_HI (x and z ranges: the box, or given),
// with the given velocity. A particle for which no free spot is found waits in the queue.
// Particles in the system + waiting = the initial count, exactly. The outlet solid flux is
// written to a file each check: time, particles out, mass out, mass flux over the outlet
// cross-section (area A, default x width × z thickness).
// Global vector: [1] removed, [2] fed back, [3] waiting, [4] mass removed [kg],
// [5] particles in system + waiting.
// Restart: the global state (queue, counters, random stream, flux-file line count) is written
// to restart files and restored when a fix riser/feed of the same ID is defined after
// read_restart; the flux file then keeps the lines written up to the restart.
// Doc: liggghts-plugin/doc/fix_riser_feed.txt
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "fix.h"

namespace pcdd::liggghts {

class FixRiserFeed : public LAMMPS_NS::Fix {
 public:
  FixRiserFeed(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixRiserFeed() override;

  int setmask() override;
  void init() override;
  void setup(int vflag) override;
  void post_integrate() override;
  void pre_exchange() override;
  double compute_vector(int i) override;
  void write_restart(FILE* fp) override;
  void restart(char* buf) override;

 private:
  // What a removed particle needs to come back as itself.
  struct Waiting {
    double tag, type, mask, radius, rmass, density;
  };
  void remove_outflow(std::vector<Waiting>& removed_here);
  std::vector<double> band_particles() const;
  void feed_waiting();
  void create(const Waiting& w, const double* x);
  void write_flux(long out, double mass_out);
  void open_flux_file();
  double now() const;

  double y_out_ = 0.0, y_lo_ = 0.0, y_hi_ = 0.0;
  double x_lo_ = 0.0, x_hi_ = 0.0, z_lo_ = 0.0, z_hi_ = 0.0;
  bool x_given_ = false, z_given_ = false;
  double velocity_[3] = {0.0, 0.0, 0.0};
  double area_ = -1.0;  // < 0: x width × z thickness
  long attempts_ = 100;
  std::string file_name_;
  std::FILE* file_ = nullptr;
  std::mt19937_64 rng_;  // the same stream on every rank: every rank makes the same choices

  std::vector<Waiting> queue_;  // identical on every rank
  long removed_ = 0, fed_ = 0;
  double mass_removed_ = 0.0;
  long initial_ = -1;
  double last_time_ = 0.0;
  long lines_written_ = 0;  // data lines in the flux file (kept on a restart)
  // The next check step (a multiple of N); a reneighbouring is forced there only if some
  // particle has left or some wait to be fed (decided in post_integrate, collectively).
  LAMMPS_NS::bigint check_step_ = 0;
  bool restored_ = false;   // state read from a restart file
  // The run's clock, update->atime, atimestep and dt at the start of the run, carried over a
  // restart (LIGGGHTS 3.8's read_restart starts its clock at 0 again).
  double clock_atime_ = 0.0, clock_dt_ = 0.0;
  long clock_atimestep_ = 0;
  // The step the restart file was written at (-1: unknown, a version-1 file): a resumed run
  // that starts at another step (reset_timestep, e.g. with another DEM step) starts its clock
  // there at the saved time (used at the first setup after the restart only).
  long saved_step_ = -1;
};

}  // namespace pcdd::liggghts
