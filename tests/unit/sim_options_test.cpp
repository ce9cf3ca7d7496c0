// tarn-sim's command line, which checks outside the project rely on.

#include <gtest/gtest.h>

#include "simtool/sim_options.h"

namespace tarn::simtool {
namespace {

Result<SimOptions> parse(std::vector<std::string> args) {
  auto line = apps::parse_command_line(kSimCommandLine, args);
  if (!line) return line.error();
  EXPECT_FALSE(line->help);
  return line->options;
}

TEST(SimOptions, ARunWithEveryOption) {
  auto o = parse({"--model",   "columns", "--size",    "64",        "--steps",   "100",
                  "--c",       "4",       "--h",       "1.5",       "--dt",      "0.02",
                  "--damping", "0.98",    "--impulse", "10,20,0.5", "--impulse", "3,4,-1",
                  "--backend", "cpu",     "--threads", "2",         "--out",     "u.exr"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_FALSE(o->bench);
  EXPECT_EQ(o->params.model, sim::Model::kColumns);
  EXPECT_EQ(o->size, 64);
  EXPECT_EQ(o->steps, 100);
  EXPECT_FLOAT_EQ(o->params.wave_speed, 4.0f);
  EXPECT_FLOAT_EQ(o->params.cell_m, 1.5f);
  EXPECT_DOUBLE_EQ(o->dt_s, 0.02);
  EXPECT_FLOAT_EQ(o->params.damping, 0.98f);
  ASSERT_EQ(o->impulses.size(), 2u);
  EXPECT_EQ(o->impulses[0].x, 10);
  EXPECT_EQ(o->impulses[0].y, 20);
  EXPECT_FLOAT_EQ(o->impulses[1].amplitude_m, -1.0f);
  EXPECT_EQ(o->threads, 2);
  EXPECT_EQ(o->out_exr, "u.exr");
}

TEST(SimOptions, DefaultsAreTheDesignDefaults) {
  auto o = parse({"--model", "wave", "--size", "8", "--steps", "1", "--out", "u.exr"});
  ASSERT_TRUE(o.ok());
  EXPECT_FLOAT_EQ(o->params.wave_speed, 5.0f);
  EXPECT_FLOAT_EQ(o->params.cell_m, 2.0f);
  EXPECT_DOUBLE_EQ(o->dt_s, 0.016);
  EXPECT_FLOAT_EQ(o->params.damping, 0.99f);
  EXPECT_EQ(o->backend, Backend::kCpu);
}

TEST(SimOptions, Bench) {
  auto o = parse({"--bench", "--sizes", "64,256", "--backend", "all", "--json", "b.json"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_TRUE(o->bench);
  EXPECT_EQ(o->sizes, (std::vector<int>{64, 256}));
  EXPECT_EQ(o->backend, Backend::kAll);
  EXPECT_EQ(o->json_file, "b.json");
}

void expect_refused(std::vector<std::string> args, const std::string& place,
                    const std::string& reason) {
  auto o = parse(args);
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.error().place, place);
  EXPECT_NE(o.error().reason.find(reason), std::string::npos) << o.error().reason;
}

TEST(SimOptions, RefusesWhatCanNeverWork) {
  const std::vector<std::string> run{"--model", "wave", "--size", "8",
                                     "--steps", "1",    "--out",  "u.exr"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = run;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_refused(with({"--c", "0"}), "--c", "above 0");
  expect_refused(with({"--c", "nan"}), "--c", "finite");
  expect_refused(with({"--h", "-2"}), "--h", "above 0");
  // The cases: each once overflowed the sub-step count and wrote NaN, exit 0.
  expect_refused(with({"--c", "1e12"}), "--c", "[0.01, 100]");
  expect_refused(with({"--h", "1e-30"}), "--h", "[0.05, 1000]");
  expect_refused(with({"--damping", "1.5"}), "--damping", "(0, 1]");
  expect_refused(with({"--impulse", "1,2"}), "--impulse", "X,Y,AMP");
  expect_refused(with({"--impulse", "8,2,1"}), "--impulse", "outside");
  // 1e38 m once made an EXR of 1.6e35 values (and Inf after a few steps), exit 0.
  expect_refused(with({"--impulse", "1,2,1e38"}), "--impulse", "within");
  expect_refused(with({"--backend", "tpu"}), "--backend", "cpu, gpu or all");
  expect_refused({"--model", "wave", "--size", "8", "--steps", "1"}, "--out", "missing");
  expect_refused({"--model", "sph", "--size", "8"}, "--model", "wave or columns");
  expect_refused({"--bench", "--out", "x.exr"}, "--bench", "only");
  expect_refused({"--bench", "--sizes", "64,,128"}, "--sizes", "sizes like");
  expect_refused(
      {"--model", "columns", "--size", "8", "--steps", "1", "--out", "u.exr", "--backend", "gpu"},
      "--backend", "wave model only");
}

}  // namespace
}  // namespace tarn::simtool
