// A run's status from its folder (exit_status, summary.json, stderr.txt) and the summary.csv
// rows: failed and timed-out runs keep their error, commas in errors are quoted.
#include "sweep/sweep_results.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace vw::sweep {
namespace {

namespace fs = std::filesystem;

fs::path run_dir(const std::string& name) {
  const fs::path d = fs::path(VW_BINARY_DIR) / "tests" / "sweep" / "results_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SweepResults, StatusFromTheRunFolder) {
  const fs::path ok = run_dir("ok");
  write(ok / "summary.json", R"({"complete": true, "vessels_arrived": 3})");
  write_exit_status(ok.string(), "exit 0");
  EXPECT_EQ(read_run_outcome(ok.string(), 10).status, RunStatus::ok);

  const fs::path late = run_dir("late");
  write_exit_status(late.string(), "timeout");
  const RunOutcome t = read_run_outcome(late.string(), 10);
  EXPECT_EQ(t.status, RunStatus::timeout);
  EXPECT_NE(t.error.find("10 s"), std::string::npos) << t.error;

  const fs::path bad = run_dir("bad");
  write(bad / "summary.json", R"({"complete": false, "error": "SUMO said no"})");
  write_exit_status(bad.string(), "exit 1");
  EXPECT_EQ(read_run_outcome(bad.string(), 10).error, "SUMO said no");

  const fs::path crash = run_dir("crash");
  write(crash / "stderr.txt", "starting\nterminate called after throwing\n\n");
  write_exit_status(crash.string(), "signal 6");
  const RunOutcome c = read_run_outcome(crash.string(), 10);
  EXPECT_EQ(c.status, RunStatus::failed);
  EXPECT_EQ(c.error, "killed by signal 6: terminate called after throwing");

  const fs::path never = run_dir("never");
  EXPECT_EQ(read_run_outcome(never.string(), 10).status, RunStatus::failed);
  EXPECT_FALSE(run_is_finished(never.string(), "{}"));
  write(ok / "scenario.json", "{\"seed\": 1}\n");
  EXPECT_TRUE(run_is_finished(ok.string(), "{\"seed\": 1}\n"));
  EXPECT_FALSE(run_is_finished(ok.string(), "{\"seed\": 2}\n"));  // the sweep changed: rerun
}

TEST(SweepResults, SummaryCsvHasOneRowPerCaseWithValuesStatusAndMetrics) {
  SweepSpec spec;
  spec.parameters = {{"scale", "/sumo/extra_args/1", {}}, {"seed", "/seed", {}}};
  std::vector<SweepCase> cases(2);
  cases[0].id = "run_0000";
  cases[0].values = {nlohmann::json(0.5), nlohmann::json(1)};
  cases[1].id = "run_0001";
  cases[1].values = {nlohmann::json(2), nlohmann::json(1)};
  std::vector<RunOutcome> outcomes(2);
  outcomes[0].status = RunStatus::ok;
  outcomes[0].summary =
      nlohmann::json::parse(R"({"vessels_arrived": 7, "travel_time_s": {"mean": 12.5},
      "observers": {"ais": {"messages_lost": 4, "name": "x"}}})");
  outcomes[1].status = RunStatus::failed;
  outcomes[1].error = "bad \"scale\", really";
  const fs::path dir = run_dir("csv");
  write_summary_csv((dir / "summary.csv").string(), spec, cases, outcomes);
  std::ifstream in(dir / "summary.csv");
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("run,scale,seed,status,error,", 0), 0u) << header;
  EXPECT_NE(header.find(",observers.ais.messages_lost"), std::string::npos) << header;
  EXPECT_EQ(header.find("observers.ais.name"), std::string::npos) << header;  // numbers only
  EXPECT_EQ(row0.rfind("run_0000,0.5,1,ok,,", 0), 0u) << row0;
  EXPECT_NE(row0.find(",7,"), std::string::npos) << row0;
  EXPECT_NE(row0.find(",12.5,"), std::string::npos) << row0;
  EXPECT_EQ(row0.substr(row0.rfind(',') + 1), "4");
  EXPECT_EQ(row1.rfind(R"(run_0001,2,1,failed,"bad ""scale"", really",)", 0), 0u) << row1;
}

}  // namespace
}  // namespace vw::sweep
