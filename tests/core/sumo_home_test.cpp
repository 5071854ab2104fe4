#include "core/sumo_home.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "../temp_path.h"

using namespace vw::core;
namespace fs = std::filesystem;

namespace {

// A folder laid out as SUMO's data needs it (data/xsd), removed with the test. The process id in
// its name keeps test processes running in parallel apart.
class FakeSumoHome {
 public:
  explicit FakeSumoHome(const std::string& name) : path_(vw::test::process_temp_path(name)) {
    fs::create_directories(path_ / "data" / "xsd");
  }
  ~FakeSumoHome() { fs::remove_all(path_); }
  std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// Restores the process's SUMO_HOME when the test ends.
class SavedSumoHome {
 public:
  SavedSumoHome() {
    if (const char* v = std::getenv("SUMO_HOME")) saved_ = v;
  }
  ~SavedSumoHome() {
    if (saved_)
      setenv("SUMO_HOME", saved_->c_str(), 1);
    else
      unsetenv("SUMO_HOME");
  }

 private:
  std::optional<std::string> saved_;
};

}  // namespace

TEST(SumoHome, UnsetOrEmptyGetsTheBuildTimePath) {
  const FakeSumoHome build("vw_sumo_home_build");
  EXPECT_EQ(resolve_sumo_home(nullptr, build.path()), build.path());
  EXPECT_EQ(resolve_sumo_home("", build.path()), build.path());
}

TEST(SumoHome, TheUsersOwnIsKept) {
  const FakeSumoHome build("vw_sumo_home_build");
  const FakeSumoHome user("vw_sumo_home_user");
  EXPECT_EQ(resolve_sumo_home(user.path().c_str(), build.path()), user.path());
}

TEST(SumoHome, AMissingFolderGivesAnErrorNamingSumoHomeAndThePath) {
  const std::string missing = vw::test::process_temp_path("no_sumo_here").string();
  for (const char* user : {static_cast<const char*>(nullptr), missing.c_str()}) {
    try {
      resolve_sumo_home(user, missing);
      FAIL() << "no error for " << missing;
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("SUMO_HOME"), std::string::npos) << message;
      EXPECT_NE(message.find(missing), std::string::npos) << message;
    }
  }
}

TEST(SumoHome, EnsureExportsTheBuildTimePathWhenUnset) {
  const SavedSumoHome saved;
  unsetenv("SUMO_HOME");
  EXPECT_EQ(ensure_sumo_home(), build_time_sumo_home());
  ASSERT_NE(std::getenv("SUMO_HOME"), nullptr);
  EXPECT_STREQ(std::getenv("SUMO_HOME"), build_time_sumo_home());
}

TEST(SumoHome, EnsureKeepsTheUsersOwn) {
  const SavedSumoHome saved;
  const FakeSumoHome user("vw_sumo_home_user_env");
  setenv("SUMO_HOME", user.path().c_str(), 1);
  EXPECT_EQ(ensure_sumo_home(), user.path());
  EXPECT_EQ(std::string(std::getenv("SUMO_HOME")), user.path());
}
