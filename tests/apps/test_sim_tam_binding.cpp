// The TAM experiment bound to simulated TAMs (SimTamBinding): occupancy and
// bytes become the experiment's events, its commands reach the world, and a
// robot that performs a task hears the verdict over the simulated IR link.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsswarm/app/sim_tam_binding.hpp"
#include "tsswarm/experiment/mark1_experiment.hpp"
#include "tsswarm/protocol/tam_robot.h"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {
namespace {

sim::WorldConfig hexagon(int robots) {
  sim::WorldConfig c;
  c.arena.sides = 6;
  c.arena.side_m = 0.9;
  c.arena.tams = 3;
  c.robots = robots;
  c.seed = 5;
  return c;
}

// Robot 0 at `out_m` in front of TAM k's mouth (negative: inside), facing in.
void place_before(sim::World& w, int robot, int k, double out_m) {
  const sim::TamBody& b = w.arena().tams()[static_cast<std::size_t>(k)];
  w.set_pose(robot, {b.mouth + b.inward * out_m, std::atan2(-b.inward.y, -b.inward.x)});
}

// Far from every TAM.
void place_centre(sim::World& w, int robot) { w.set_pose(robot, {{0, 0}, 0}); }

// An experiment that writes down what it is told.
struct EventLog final : experiment::Experiment {
  void init(std::uint64_t seed, int tam_count) override {
    log.push_back("init " + std::to_string(seed) + " " + std::to_string(tam_count));
  }
  void on_robot_entered(int tam, double t) override { log.push_back("enter " + std::to_string(tam) + at(t)); }
  void on_robot_left(int tam, double t) override { log.push_back("leave " + std::to_string(tam) + at(t)); }
  void on_byte(int tam, std::uint8_t b, double t) override {
    log.push_back("byte " + std::to_string(tam) + " " + std::to_string(b) + at(t));
  }
  void step(double) override { ++steps; }
  bool finished() const override { return false; }
  static std::string at(double t) { return " @" + std::to_string(static_cast<int>(std::lround(t * 10))); }

  std::vector<std::string> log;
  int steps = 0;
};

TEST(SimTamBinding, OccupancyAndBytesBecomeEventsInOrder) {
  sim::World w(hexagon(1));
  place_centre(w, 0);
  std::vector<std::uint8_t> to_send;
  struct Sender final : hal::Controller {
    Sender(const hal::RobotDevices& d, std::vector<std::uint8_t>& q) : d_(d), q_(q) {}
    void step() override {
      for (const auto b : q_) d_.tam_link.send_byte(b);
      q_.clear();
    }
    hal::RobotDevices d_;
    std::vector<std::uint8_t>& q_;
  };
  w.attach_controllers([&](const hal::RobotDevices& d, int) { return std::make_unique<Sender>(d, to_send); });
  SimTamBinding binding(w);
  EventLog exp;
  binding.attach(exp, 42);
  ASSERT_EQ(exp.log, std::vector<std::string>{"init 42 3"});

  w.step();
  binding.step();  // nothing happened
  EXPECT_EQ(exp.log.size(), 1u);
  EXPECT_EQ(exp.steps, 1);

  place_before(w, 0, 1, -0.05);  // inside TAM 1
  to_send = {7, 8};
  w.step();
  binding.step();
  EXPECT_EQ(exp.log, (std::vector<std::string>{"init 42 3", "enter 1 @2", "byte 1 7 @2", "byte 1 8 @2"}));

  w.step();
  binding.step();  // still inside: no new event
  EXPECT_EQ(exp.log.size(), 4u);

  place_centre(w, 0);
  to_send = {9};  // sent outside any TAM: lost
  w.step();
  binding.step();
  EXPECT_EQ(exp.log.back(), "leave 1 @4");
  EXPECT_EQ(exp.log.size(), 5u);
  EXPECT_EQ(exp.steps, 4);
}

TEST(SimTamBinding, RobotsAlreadyInsideAreReportedAtAttach) {
  sim::World w(hexagon(2));
  place_before(w, 0, 2, -0.05);
  place_centre(w, 1);
  SimTamBinding binding(w);
  EventLog exp;
  binding.attach(exp, 1);
  EXPECT_EQ(exp.log, (std::vector<std::string>{"init 1 3", "enter 2 @0"}));
}

TEST(SimTamBinding, CommandsReachTheWorld) {
  sim::World w(hexagon(1));
  SimTamBinding binding(w);
  binding.set_colour(2, hal::Colour::white);
  binding.set_robot_byte(0, TAM_ROBOT_HELLO);
  EXPECT_EQ(w.tam(2).colour, hal::Colour::white);
  EXPECT_EQ(w.tam(0).byte_to_robot, TAM_ROBOT_HELLO);
  binding.set_robot_byte(0, std::nullopt);
  EXPECT_FALSE(w.tam(0).byte_to_robot);
}

// A tiny robot behaviour for the tests: drive into the booth, answer HELLO
// with the ID, wait for the verdict, back out, stop.
struct TaskScript {
  enum class Phase { drive_in, answer, back_out, done } phase = Phase::drive_in;
  std::vector<std::uint8_t> heard;
  std::optional<std::uint8_t> verdict;
  int hello_step = -1, verdict_step = -1, back_steps = 0;
};

class TaskRobot final : public hal::Controller {
 public:
  TaskRobot(const hal::RobotDevices& d, TaskScript& s) : d_(d), s_(s) {}
  void step() override {
    for (const auto b : d_.tam_link.received()) {
      s_.heard.push_back(b);
      if (b == TAM_ROBOT_HELLO && s_.phase == TaskScript::Phase::drive_in) {
        s_.phase = TaskScript::Phase::answer;
        s_.hello_step = static_cast<int>(d_.clock.step());
      }
      if ((b == TAM_ROBOT_RIGHT || b == TAM_ROBOT_WRONG) && s_.phase == TaskScript::Phase::answer) {
        s_.verdict = b;
        s_.verdict_step = static_cast<int>(d_.clock.step());
        s_.phase = TaskScript::Phase::back_out;
      }
    }
    switch (s_.phase) {
      case TaskScript::Phase::drive_in: d_.wheels.set_speed_cm_s(5, 5); break;
      case TaskScript::Phase::answer:
        d_.wheels.set_speed_cm_s(0, 0);
        d_.tam_link.send_byte(d_.robot_id);
        break;
      case TaskScript::Phase::back_out:
        d_.wheels.set_speed_cm_s(-5, -5);
        if (++s_.back_steps == 40) s_.phase = TaskScript::Phase::done;  // 20 cm
        break;
      case TaskScript::Phase::done: d_.wheels.set_speed_cm_s(0, 0); break;
    }
  }

 private:
  hal::RobotDevices d_;
  TaskScript& s_;
};

class SimTask : public ::testing::Test {
 protected:
  SimTask() : world(hexagon(1)), binding(world), exp(binding, {.task_duration_s = 2.0, .target_sequences = 1}) {
    place_centre(world, 0);
    world.attach_controllers([this](const hal::RobotDevices& d, int) { return std::make_unique<TaskRobot>(d, script); });
    binding.attach(exp, 11);
  }
  // Sends the robot into TAM k from 8 cm in front of it; runs until it has
  // backed out (at most 30 s).
  void do_task(int k) {
    script = TaskScript{};
    place_before(world, 0, k, 0.08);
    for (int s = 0; s < 300 && script.phase != TaskScript::Phase::done; ++s) {
      world.step();
      binding.step();
      if (world.tam(k).occupant == 0) was_inside = true;
    }
    ASSERT_EQ(script.phase, TaskScript::Phase::done) << "the robot never got its verdict at TAM " << k;
  }
  int hidden(int i) const { return exp.record().hidden_tams[static_cast<std::size_t>(i)]; }

  sim::World world;
  SimTamBinding binding;
  experiment::Mark1Experiment exp;
  TaskScript script;
  bool was_inside = false;
};

TEST_F(SimTask, InitColoursTheSimulatedTams) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(world.tam(k).colour, exp.record().tam_colours[static_cast<std::size_t>(k)]);
    EXPECT_FALSE(world.tam(k).byte_to_robot);
  }
}

TEST_F(SimTask, TheRightFirstTaskIsHeardAsRightAndCounted) {
  const int k = hidden(0);
  do_task(k);
  EXPECT_TRUE(was_inside);
  EXPECT_EQ(script.verdict, TAM_ROBOT_RIGHT);
  // HELLO, then WORKING while the task lasts, then the verdict.
  ASSERT_FALSE(script.heard.empty());
  EXPECT_EQ(script.heard.front(), TAM_ROBOT_HELLO);
  EXPECT_NE(std::find(script.heard.begin(), script.heard.end(), TAM_ROBOT_WORKING), script.heard.end());
  // The task lasts 2 s from the ID (sent right after HELLO was heard).
  EXPECT_GE(script.verdict_step - script.hello_step, 20);
  EXPECT_LE(script.verdict_step - script.hello_step, 24);
  EXPECT_EQ(exp.record().tasks_right, 1);
  EXPECT_EQ(exp.record().tasks_wrong, 0);
  EXPECT_EQ(exp.ledger().progress(0), 1);
  // The robot backed out: the booth is empty and silent.
  EXPECT_EQ(world.tam(k).occupant, -1);
  EXPECT_FALSE(world.tam(k).byte_to_robot);
  EXPECT_EQ(exp.booth(k).state(), experiment::BoothState::empty);
}

TEST_F(SimTask, AWrongTaskIsHeardAsWrong) {
  do_task((hidden(0) + 1) % 3);
  EXPECT_EQ(script.verdict, TAM_ROBOT_WRONG);
  EXPECT_EQ(exp.record().tasks_wrong, 1);
  EXPECT_EQ(exp.ledger().progress(0), 0);
}

TEST_F(SimTask, TheWholeSequenceCountsAndFinishesTheRun) {
  do_task(hidden(0));
  do_task(hidden(0));  // again: wrong
  EXPECT_EQ(script.verdict, TAM_ROBOT_WRONG);
  do_task(hidden(1));
  EXPECT_FALSE(exp.finished());
  do_task(hidden(2));
  EXPECT_EQ(script.verdict, TAM_ROBOT_RIGHT);
  ASSERT_EQ(exp.record().sequences(), 1);
  EXPECT_TRUE(exp.finished());
  EXPECT_EQ(exp.record().tasks_right, 3);
  EXPECT_EQ(exp.record().tasks_wrong, 1);
  // The sequence was completed when the last verdict was given, before the
  // robot heard it.
  EXPECT_LE(exp.record().sequence_times_s[0], world.time_s());
  EXPECT_GT(exp.record().sequence_times_s[0], 0.0);
  EXPECT_EQ(exp.ledger().progress(0), 0);
}

TEST_F(SimTask, ARobotPulledOutEarlyHasNotPerformedTheTask) {
  const int k = hidden(0);
  script = TaskScript{};
  place_before(world, 0, k, 0.08);
  for (int s = 0; s < 300 && script.phase != TaskScript::Phase::answer; ++s) {
    world.step();
    binding.step();
  }
  ASSERT_EQ(script.phase, TaskScript::Phase::answer);
  for (int s = 0; s < 5; ++s) {  // the ID is in, the task has begun
    world.step();
    binding.step();
  }
  ASSERT_EQ(exp.booth(k).state(), experiment::BoothState::working);
  place_centre(world, 0);  // lifted out
  for (int s = 0; s < 40; ++s) {
    world.step();
    binding.step();
  }
  EXPECT_FALSE(script.verdict);
  EXPECT_EQ(exp.record().tasks_right + exp.record().tasks_wrong, 0);
  EXPECT_EQ(exp.record().tasks_abandoned, 1);
  EXPECT_FALSE(world.tam(k).byte_to_robot);
}

}  // namespace
}  // namespace tsswarm::app
