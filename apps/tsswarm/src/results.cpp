#include "tsswarm/app/results.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "tsswarm/app/config_dump.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace tsswarm::app {

std::string hash_hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json task_sequencing_json(const TaskSequencingReport& r) {
  using nlohmann::json;
  const auto opt = [](const auto& v) { return v ? json(*v) : json(nullptr); };
  json hidden = json::array();
  for (const auto c : r.hidden_sequence) hidden.push_back(std::string(hal::colour_name(c)));
  json inv = nullptr;
  if (r.invariants)
    inv = {{"steps_checked", r.invariants->steps_checked},
           {"two_tails_steps", r.invariants->two_tails_steps},
           {"two_guardians_steps", r.invariants->two_guardians_steps},
           {"contradicting_steps", r.invariants->contradicting_steps},
           {"two_leaders_steps", r.invariants->two_leaders_steps},
           {"duplicate_label_steps", r.invariants->duplicate_label_steps},
           {"candidate_split_steps", r.invariants->candidate_split_steps},
           {"slow_agreement_steps", r.invariants->slow_agreement_steps},
           {"ok", r.invariants->ok()},
           {"first_violation", r.invariants->first_violation.empty() ? json(nullptr)
                                                                     : json(r.invariants->first_violation)}};
  json mk2 = nullptr;
  if (r.mark2)
    mk2 = {{"loop_closed_s", opt(r.mark2->loop_closed_s)},
           {"labelled_s", opt(r.mark2->labelled_s)},
           {"solved_s", opt(r.mark2->solved_s)},
           {"candidates_tested", r.mark2->candidates_tested},
           {"final_upi", r.mark2->final_upi},
           {"hidden_upi", r.mark2->hidden_upi},
           {"branch_sizes", r.mark2->branch_sizes},
           {"branch_contacts", r.mark2->branch_contacts},
           {"agreement_bound_s", r.mark2->agreement_bound_s},
           {"longest_disagreement_s", r.mark2->longest_disagreement_s}};
  json out = {{"variant", r.variant},
          {"m", r.m},
          {"hidden_sequence", std::move(hidden)},
          {"sequences", r.sequences()},
          {"sequence_times_s", r.sequence_times_s},
          {"time_to_1_s", opt(r.time_to(1))},
          {"time_to_5_s", opt(r.time_to(5))},
          {"time_to_10_s", opt(r.time_to(10))},
          {"target_sequences", r.target_sequences},
          {"task_duration_s", r.task_duration_s},
          {"tasks_right", r.tasks_right},
          {"tasks_wrong", r.tasks_wrong},
          {"tasks_abandoned", r.tasks_abandoned},
          {"success", r.success},
          {"chain_complete_s", opt(r.chain_complete_s)},
          {"chain_members", opt(r.chain_members)},
          {"failure_cause", opt(r.failure_cause)},
          {"invariants", std::move(inv)}};
  if (r.mark2) out["mark2"] = std::move(mk2);
  return out;
}

nlohmann::json results_json(const Experiment& e, const sim::World& w, double wall_s,
                            const std::optional<TaskSequencingReport>& sequencing) {
  using nlohmann::json;
  const auto steps = w.steps_done();
  const int robots = w.robot_count();
  const double robot_steps = static_cast<double>(steps) * robots;
  const double sim_s = w.time_s();
  // A rate over no measurable wall time is written as null.
  const auto rate = [&](double x) { return wall_s > 0 ? json(x / wall_s) : json(nullptr); };
  const auto per_robot_step = [&](std::uint64_t n) {
    return robot_steps > 0 ? json(static_cast<double>(n) / robot_steps) : json(nullptr);
  };

  json j;
  j["tsswarm_version"] = TSSWARM_VERSION;
  j["name"] = e.name;
  j["source"] = e.source;
  j["config"] = config_json(e);
  j["seed"] = e.world.seed;
  j["robots"] = robots;
  j["threads"] = w.threads();
  j["steps"] = steps;
  j["step_s"] = hal::kControlPeriodS;
  j["simulated_time_s"] = sim_s;
  j["wall_time_s"] = wall_s;
  j["real_time_factor"] = rate(sim_s);
  j["robot_steps_per_s"] = rate(robot_steps);
  j["range_gain_k"] = w.range_gain_k();

  const auto& st = w.stats();
  j["stats"] = {{"rab_packets", st.rab_packets},
                {"blobs", st.blobs},
                {"contacts", st.contacts},
                {"mean_rab_packets_per_robot_step", per_robot_step(st.rab_packets)},
                {"mean_blobs_per_robot_step", per_robot_step(st.blobs)}};

  const auto& a = w.arena();
  j["arena"] = {{"sides", a.sides()},
                {"side_m", a.side_m()},
                {"apothem_m", a.apothem_m()},
                {"circumradius_m", a.circumradius_m()},
                {"area_m2", a.area_m2()}};

  json poses = json::array();
  for (int i = 0; i < robots; ++i) {
    const auto p = w.pose(i);
    poses.push_back({{"robot", i},
                     {"x_m", p.position.x},
                     {"y_m", p.position.y},
                     {"heading_rad", p.heading},
                     {"led", std::string(hal::colour_name(w.actuation(i).rgb))}});
  }
  j["final_poses"] = std::move(poses);

  json tams = json::array();
  for (int k = 0; k < w.tam_count(); ++k) {
    const auto& t = w.tam(k);
    const auto& body = a.tams()[static_cast<std::size_t>(k)];
    tams.push_back({{"tam", k},
                    {"colour", std::string(hal::colour_name(t.colour))},
                    {"occupant", t.occupant >= 0 ? json(t.occupant) : json(nullptr)},
                    {"mouth_m", {body.mouth.x, body.mouth.y}}});
  }
  j["tams"] = std::move(tams);
  if (sequencing) j["task_sequencing"] = task_sequencing_json(*sequencing);
  j["state_hash"] = hash_hex(w.state_hash());
  return j;
}

void write_results(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write the results file " + path.string());
  out << j.dump(2) << "\n";
  out.close();
  if (!out) throw std::runtime_error("error while writing the results file " + path.string());
}

void print_summary(std::ostream& out, const nlohmann::json& r) {
  const auto num = [](const nlohmann::json& v, const char* fmt) {
    if (!v.is_number()) return std::string("n/a");
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  const auto& cfg = r["config"];
  out << r["name"].get<std::string>() << " (seed " << r["seed"].get<std::uint64_t>() << "): "
      << r["robots"].get<int>() << " robots, " << r["arena"]["sides"].get<int>() << "-sided arena, side "
      << num(r["arena"]["side_m"], "%.3f") << " m, " << r["tams"].size() << " TAMs, controller "
      << cfg["controller"]["type"].get<std::string>() << "\n";
  out << "  simulated " << num(r["simulated_time_s"], "%.1f") << " s in " << r["steps"].get<std::uint64_t>()
      << " steps; wall time " << num(r["wall_time_s"], "%.3f") << " s on " << r["threads"].get<int>()
      << " thread(s); real-time factor " << num(r["real_time_factor"], "%.0f") << "; "
      << num(r["robot_steps_per_s"], "%.0f") << " robot-steps/s\n";
  const auto& st = r["stats"];
  out << "  per robot-step: " << num(st["mean_rab_packets_per_robot_step"], "%.2f") << " RAB packets, "
      << num(st["mean_blobs_per_robot_step"], "%.2f") << " camera blobs; " << st["contacts"].get<std::uint64_t>()
      << " contacts\n";
  out << "  TAMs:";
  for (const auto& t : r["tams"]) {
    out << " " << t["tam"].get<int>() << "=" << t["colour"].get<std::string>();
    if (!t["occupant"].is_null()) out << "(robot " << t["occupant"].get<int>() << ")";
  }
  out << "\n";
  if (const auto it = r.find("task_sequencing"); it != r.end() && it->is_object()) {
    const auto& ts = *it;
    out << "  task sequencing (" << ts["variant"].get<std::string>() << ", m = " << ts["m"].get<int>()
        << "): hidden sequence";
    const char* sep = " ";
    for (const auto& c : ts["hidden_sequence"]) {
      out << sep << c.get<std::string>();
      sep = " -> ";
    }
    out << "\n    " << ts["sequences"].get<int>() << " of " << ts["target_sequences"].get<int>()
        << " correct sequences (" << (ts["success"].get<bool>() ? "success" : "target not reached") << "); 1st "
        << num(ts["time_to_1_s"], "%.1f s") << ", 5th " << num(ts["time_to_5_s"], "%.1f s") << ", 10th "
        << num(ts["time_to_10_s"], "%.1f s") << "; tasks " << ts["tasks_right"].get<int>() << " right, "
        << ts["tasks_wrong"].get<int>() << " wrong, " << ts["tasks_abandoned"].get<int>() << " abandoned\n";
    if (ts.contains("chain_members") && !ts["chain_members"].is_null()) {
      out << "    " << (ts["chain_complete_s"].is_number() ? "chain complete " + num(ts["chain_complete_s"], "at %.1f s")
                                                          : std::string("chain not complete"))
          << "; " << ts["chain_members"].get<int>()
          << " chain members at the end";
      if (ts.contains("invariants") && ts["invariants"].is_object())
        out << "; invariants " << (ts["invariants"]["ok"].get<bool>() ? "held at every step" : "VIOLATED");
      out << "\n";
    }
    if (ts.contains("failure_cause") && ts["failure_cause"].is_string())
      out << "    failed: " << ts["failure_cause"].get<std::string>() << "\n";
  }
  out << "  state hash " << r["state_hash"].get<std::string>() << "\n";
}

}  // namespace tsswarm::app
