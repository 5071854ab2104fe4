// The one rule for output files (io/output_file.h): NAME.partial until the run completes.
#include "io/output_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../temp_path.h"

namespace fs = std::filesystem;
using vw::io::OutputError;
using vw::io::OutputFile;
using vw::io::RunOutputs;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = vw::test::process_temp_path("output_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(OutputFile, WithoutARunItIsRenamedWhenClosed) {
  const fs::path dir = fresh_folder("alone");
  OutputFile f((dir / "sub" / "a.log").string());  // missing folders are made
  f.print("%d,%s\n", 42, "x");
  f.write(std::string("tail"));
  EXPECT_TRUE(fs::exists(dir / "sub" / "a.log.partial"));
  EXPECT_FALSE(fs::exists(dir / "sub" / "a.log"));
  f.close();
  EXPECT_FALSE(fs::exists(dir / "sub" / "a.log.partial"));
  EXPECT_EQ(text_of(dir / "sub" / "a.log"), "42,x\ntail");
  f.close();  // idempotent
  EXPECT_THROW(f.write("more", 4), OutputError);
  fs::remove_all(dir);
}

TEST(OutputFile, NotClosedStaysPartial) {
  const fs::path dir = fresh_folder("unclosed");
  {
    OutputFile f((dir / "a.log").string());
    f.print("half");
  }
  EXPECT_EQ(text_of(dir / "a.log.partial"), "half");
  EXPECT_FALSE(fs::exists(dir / "a.log"));
  fs::remove_all(dir);
}

TEST(RunOutputs, ARunRenamesOnlyOnCommit) {
  const fs::path dir = fresh_folder("run");
  RunOutputs run;
  EXPECT_EQ(RunOutputs::active(), &run);
  EXPECT_THROW(RunOutputs second, std::logic_error);  // one run at a time
  OutputFile a((dir / "a.csv").string()), b((dir / "b.pcap").string());
  a.print("a");
  b.print("b");
  a.close();
  b.close();
  EXPECT_TRUE(fs::exists(dir / "a.csv.partial"));  // closed, not yet renamed
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
  run.commit();
  EXPECT_EQ(text_of(dir / "a.csv"), "a");
  EXPECT_EQ(text_of(dir / "b.pcap"), "b");
  EXPECT_FALSE(fs::exists(dir / "b.pcap.partial"));
  fs::remove_all(dir);
}

TEST(RunOutputs, DiscardRemovesThePartialFiles) {
  const fs::path dir = fresh_folder("discard");
  RunOutputs run;
  OutputFile a((dir / "a.log").string());
  a.close();
  run.discard();
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(RunOutputs, TwoOutputsCannotShareAFile) {
  const fs::path dir = fresh_folder("clash");
  RunOutputs run;
  OutputFile a((dir / "same.log").string());
  a.print("first");
  a.flush();
  try {
    OutputFile b((dir / "." / "same.log").string());
    FAIL() << "a second writer of one file must be refused";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("same.log"), std::string::npos) << e.what();
  }
  EXPECT_EQ(text_of(dir / "same.log.partial"), "first");  // not truncated by the refused one
  fs::remove_all(dir);
}

TEST(OutputFile, AFullDiskIsAnErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = fresh_folder("full");
  // PATH.partial leads to /dev/full, where every write fails with ENOSPC.
  fs::create_symlink("/dev/full", dir / "a.log.partial");
  OutputFile f((dir / "a.log").string());
  std::string message;
  try {
    for (int i = 0; i < 100000; ++i) f.print("%d a line of the log\n", i);
    f.close();
  } catch (const OutputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("a.log.partial"), std::string::npos) << message;
  EXPECT_NE(message.find("No space left"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "a.log"));
  fs::remove_all(dir);
}
