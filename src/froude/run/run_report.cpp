// What a run reports: its status's name and summary.json.
#include "froude/run/run_loop.hpp"

namespace froude {

const char* status_name(RunStatus s) {
  switch (s) {
  case RunStatus::finished: return "finished";
  case RunStatus::interrupted: return "interrupted";
  case RunStatus::unstable: return "unstable";
  case RunStatus::output_failed: return "output_failed";
  }
  return "unknown";
}

io::JsonSummary RunReport::summary() const {
  io::JsonSummary j;
  j.set("status", status_name(status));
  if (!message.empty()) j.set("message", message);
  j.set("particles", double(particles));
  j.set("fluid_particles", double(fluid_particles));
  j.set("boundary_particles", double(boundary_particles));
  j.set("steps", double(steps));
  j.set("sim_time_s", sim_time_s);
  j.set("wall_time_s", wall_time_s);
  j.set("step_loop_s", step_loop_s);
  j.set("setup_s", setup_s);
  j.set("output_s", output_s);
  j.set("particle_steps_per_s", particle_steps_per_s);
  j.set("steps_per_s", steps_per_s);
  j.set("interactions_per_s", interactions_per_s);
  j.set("bytes_per_particle", bytes_per_particle);
  j.set("lane_use", lane_use);
  j.set("neighbour_search_s", neighbour_s);
  j.set("forces_s", forces_s);
  j.set("integration_s", integration_s);
  j.set("other_s", other_s);
  j.set("excluded_particles", double(excluded));
  if (open_boundaries) {
    j.set("particles_in", double(particles_in));
    j.set("particles_out", double(particles_out));
    j.set("particles_removed", double(particles_removed));
  }
  j.set("dt_clamped_steps", double(dt_clamped_steps));
  j.set("c0_mps", c0);
  j.set("h_m", h);
  j.set("last_dt_s", dt_last);
  j.set("threads", double(threads));
  j.set("instruction_set", instruction_set);
  j.set("backend", backend);
  if (backend == "device") {
    j.set("device", device);
    j.set("host_copies", host_copies);
  }
  if (resumed_from_s >= 0) j.set("resumed_from_s", resumed_from_s);
  if (ranks > 1) {
    j.set("ranks", double(ranks));
    j.set("rank_owned_particles", rank_owned);
    j.set("rank_ghost_particles", rank_ghosts);
    j.set("rank_compute_s", rank_compute_s);
    j.set("rank_communication_s", rank_comm_s);
    j.set("rank_bytes_sent", rank_bytes);
    j.set("rank_messages_sent", rank_messages);
    j.set("rebalances", double(rebalances));
  }
  if (!last_checkpoint.empty()) j.set("last_checkpoint", last_checkpoint);
  return j;
}

} // namespace froude
