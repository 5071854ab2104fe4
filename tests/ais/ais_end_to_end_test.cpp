// End to end with real SUMO: vwsim runs the dense demo waterway (83 vessels under way) with two
// shore stations streaming !AIVDM over UDP to sockets this test reads on 127.0.0.1. libais
// decodes the streams and every position report must equal truth.csv at its fix time. A second
// run with the same seed writes identical AIS logs; another seed does not. gpsd, reading a
// station's UDP stream, reports the same positions to its JSON clients.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "../loopback_socket.h"
#include "ais/ais_static_data.h"
#include "ais_test_util.h"

using namespace vw::ais;
using Json = nlohmann::json;

namespace {

constexpr double kStartUtc = 1781078400.0;  // the scenario's start_utc default
constexpr double kPosTol_deg = 0.5 / 600000.0 + 1e-8;

// A port that was free a moment ago (for a program the test starts).
std::uint16_t free_port(int type) {
  std::uint16_t port = 0;
  ::close(vw::test::bound_loopback_socket(type, port));
  return port;
}

struct UdpListener {
  int fd = -1;
  std::uint16_t port = 0;
  std::string data;
  UdpListener() {
    fd = vw::test::bound_loopback_socket(SOCK_DGRAM, port);
    int size = 8 << 20;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  }
  ~UdpListener() { ::close(fd); }
};

// Reads both sockets until `stop` and nothing more arrives; counts datagrams.
void read_until(std::vector<UdpListener*> sockets, std::atomic<bool>& stop,
                std::vector<long>& datagrams) {
  std::vector<pollfd> fds;
  for (auto* s : sockets) fds.push_back({s->fd, POLLIN, 0});
  char buf[65536];
  while (true) {
    const int n = ::poll(fds.data(), fds.size(), 200);
    if (n == 0 && stop) break;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      const ssize_t got = ::recv(fds[i].fd, buf, sizeof buf, 0);
      if (got > 0) sockets[i]->data.append(buf, static_cast<std::size_t>(got)), ++datagrams[i];
    }
  }
}

std::string scenario_json(std::uint16_t south_port, std::uint16_t north_port, int seed,
                          double duration_s) {
  Json s = Json::parse(test::slurp(std::string(VW_SOURCE_DIR) + "/scenarios/ais_dense.json"));
  s["sumo"]["config"] = std::string(VW_SOURCE_DIR) + "/sumo_net/demo/dense/dense.sumocfg";
  s["seed"] = seed;
  s["time"]["duration_s"] = duration_s;
  auto& south = s["shore_stations"]["south"]["ais"]["output"];
  south["udp"] = {{"host", "127.0.0.1"}, {"port", south_port}, {"tag_block", true}};
  auto& north = s["shore_stations"]["north"]["ais"]["output"];
  north["udp"] = {{"host", "127.0.0.1"}, {"port", north_port}, {"tag_block", true}};
  s["ais"]["own_ship"]["output"]["udp"] = false;
  return s.dump(2);
}

struct TruthRow {
  double lat = 0, lon = 0, heading = 0, sog_mps = 0, cog = 0;
};

// truth.csv → (vessel id, t_s rounded) → row.
std::map<std::pair<std::string, long>, TruthRow> read_truth(const std::string& path) {
  std::map<std::pair<std::string, long>, TruthRow> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::size_t a = 0, b;
    while ((b = line.find(',', a)) != std::string::npos)
      f.push_back(line.substr(a, b - a)), a = b + 1;
    f.push_back(line.substr(a));
    TruthRow r{std::stod(f[5]), std::stod(f[6]), std::stod(f[7]), std::stod(f[9]),
               std::stod(f[10])};
    rows[{f[1], std::lround(std::stod(f[0]))}] = r;
  }
  return rows;
}

struct E2eRun {
  std::string out;
  std::string south_stream, north_stream;
  long south_datagrams = 0, north_datagrams = 0;
  Json summary;
  int status = -1;
};

// south_port_override: send the south station's stream there instead of to this test.
E2eRun run_vwsim(const std::string& name, int seed, double duration_s,
                 std::uint16_t south_port_override = 0) {
  E2eRun r;
  r.out = test::temp_dir(name);
  UdpListener south, north;
  const std::string scenario = r.out + "/scenario.json";
  std::ofstream(scenario) << scenario_json(south_port_override ? south_port_override : south.port,
                                           north.port, seed, duration_s);
  std::atomic<bool> stop{false};
  std::vector<long> datagrams(2, 0);
  std::thread reader(read_until, std::vector<UdpListener*>{&south, &north}, std::ref(stop),
                     std::ref(datagrams));
  const std::string vwsim = std::string(VW_BINARY_DIR) + "/bin/vwsim";
  r.status = std::system(("SUMO_HOME=/usr/share/sumo " + vwsim + " run " + scenario + " --out " +
                          r.out + "/run --quiet > " + r.out + "/vwsim.log 2>&1")
                             .c_str());
  stop = true;
  reader.join();
  r.south_stream = south.data;
  r.north_stream = north.data;
  r.south_datagrams = datagrams[0];
  r.north_datagrams = datagrams[1];
  std::ofstream(r.out + "/south_udp.txt") << r.south_stream;
  std::ofstream(r.out + "/north_udp.txt") << r.north_stream;
  if (std::ifstream(r.out + "/run/summary.json"))
    r.summary = Json::parse(test::slurp(r.out + "/run/summary.json"));
  return r;
}

const E2eRun& first_run() {
  static const E2eRun r = run_vwsim("e2e_a", 7, 300.0);
  return r;
}

long fix_second(const Json& m) {
  const long c = m["c"].get<long>();
  const int stamp = m["timestamp"].get<int>();
  return c - ((c % 60 - stamp) % 60 + 60) % 60;
}

}  // namespace

TEST(AisEndToEnd, TwoShoreStationsStreamWhatSumoTrafficDoes) {
  const E2eRun& r = first_run();
  ASSERT_EQ(r.status, 0) << test::slurp(r.out + "/vwsim.log");
  const Json& ais = r.summary["observers"]["ais"];
  ASSERT_GE(r.summary["vessels_under_way_max"].get<int>(), 50);
  ASSERT_EQ(ais["mmsi_clashes_resolved"].get<int>(), 0);  // so MMSIs follow from the ids
  // Every datagram sent arrived (loopback, a reader that keeps up).
  EXPECT_EQ(r.south_datagrams, ais["receivers"]["south"]["udp"]["sent_datagrams"].get<long>());
  EXPECT_EQ(r.north_datagrams, ais["receivers"]["north"]["udp"]["sent_datagrams"].get<long>());

  const auto truth = read_truth(r.out + "/run/truth.csv");
  std::map<std::uint32_t, std::string> id_of_mmsi;
  for (const auto& [key, row] : truth) {
    const std::uint32_t mmsi = key.first == "dense_river_1_down.200"
                                   ? 211512340u
                                   : default_static_data(key.first, test::cargo_type()).mmsi;
    id_of_mmsi[mmsi] = key.first;
  }
  std::set<std::uint32_t> heard;
  int checked = 0;
  for (const char* station : {"south", "north"}) {
    const auto messages = test::libais_decode(r.out + "/" + station + "_udp.txt");
    ASSERT_GT(messages.size(), 500u) << station;
    for (const auto& m : messages) {
      EXPECT_EQ(m["source"].get<std::string>(), station);
      const int id = m["id"].get<int>();
      if (id != 1 && id != 2 && id != 3 && id != 18) continue;
      const auto mmsi = m["mmsi"].get<std::uint32_t>();
      ASSERT_TRUE(id_of_mmsi.count(mmsi)) << m.dump();
      heard.insert(mmsi);
      const long t = fix_second(m) - static_cast<long>(kStartUtc);
      const auto it = truth.find({id_of_mmsi[mmsi], t});
      ASSERT_NE(it, truth.end()) << "no truth for " << id_of_mmsi[mmsi] << " at " << t;
      const TruthRow& tr = it->second;
      EXPECT_NEAR(m["y"].get<double>(), tr.lat, kPosTol_deg) << m.dump();
      EXPECT_NEAR(m["x"].get<double>(), tr.lon, kPosTol_deg) << m.dump();
      EXPECT_NEAR(m["sog"].get<double>(), vw::core::mps_to_kn(tr.sog_mps), 0.05 + 1e-3) << m.dump();
      EXPECT_LE(std::abs(std::remainder(m["cog"].get<double>() - tr.cog, 360.0)), 0.05 + 1e-3)
          << m.dump();
      EXPECT_LE(std::abs(std::remainder(m["true_heading"].get<double>() - tr.heading, 360.0)),
                0.5 + 1e-3)
          << m.dump();
      ++checked;
    }
  }
  EXPECT_GE(heard.size(), 50u);
  EXPECT_GT(checked, 2000);
  std::printf("  %d position reports checked against truth.csv, %zu vessels heard\n", checked,
              heard.size());
}

TEST(AisEndToEnd, NorthStationHearsOnlyWithinItsRange) {
  const E2eRun& r = first_run();
  ASSERT_EQ(r.status, 0);
  const Json& north = r.summary["observers"]["ais"]["receivers"]["north"];
  EXPECT_GT(north["out_of_range"].get<long>(), 0);  // its 12-km limit cuts the south end
  EXPECT_GT(north["received"].get<long>(), 0);
  EXPECT_EQ(r.summary["observers"]["ais"]["receivers"]["south"]["out_of_range"].get<long>(), 0);
}

TEST(AisEndToEnd, SameSeedSameAisLogs) {
  const E2eRun& a = first_run();
  ASSERT_EQ(a.status, 0);
  const E2eRun b = run_vwsim("e2e_b", 7, 300.0);
  ASSERT_EQ(b.status, 0);
  for (const char* log : {"ais_south.log", "ais_north.log", "ais_own_ship.log"}) {
    const std::string la = test::slurp(a.out + "/run/" + log);
    ASSERT_FALSE(la.empty()) << log;
    EXPECT_TRUE(la == test::slurp(b.out + "/run/" + log))
        << log << " differs between runs with one seed";
  }
  EXPECT_EQ(a.south_stream, b.south_stream);
  const E2eRun c = run_vwsim("e2e_c", 8, 300.0);
  ASSERT_EQ(c.status, 0);
  EXPECT_NE(test::slurp(a.out + "/run/ais_south.log"), test::slurp(c.out + "/run/ais_south.log"))
      << "another seed should choose other slots";
}

// gpsd (reading the south station's UDP stream, as a VTS would run it) hands its JSON clients
// the positions of the vessels in truth.csv.
TEST(AisEndToEnd, GpsdReadingOurUdpPortReportsTheTruePositions) {
  const std::uint16_t udp_port = free_port(SOCK_DGRAM);
  const std::uint16_t control_port = free_port(SOCK_STREAM);
  const pid_t gpsd = ::fork();
  if (gpsd == 0) {
    const std::string port = std::to_string(control_port);
    const std::string source = "udp://127.0.0.1:" + std::to_string(udp_port);
    ::execlp("gpsd", "gpsd", "-N", "-n", "-S", port.c_str(), source.c_str(),
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_GT(gpsd, 0);
  // Connect as a client (gpsd needs a moment to listen) and ask for JSON.
  int client = -1;
  for (int attempt = 0; attempt < 50 && client < 0; ++attempt) {
    ::usleep(100000);
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(control_port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0)
      client = fd;
    else
      ::close(fd);
  }
  ASSERT_GE(client, 0) << "gpsd did not start";
  const std::string watch = "?WATCH={\"enable\":true,\"json\":true};\n";
  ASSERT_EQ(::send(client, watch.data(), watch.size(), 0), static_cast<ssize_t>(watch.size()));
  ::usleep(300000);
  std::string json_stream;
  std::atomic<bool> stop{false};
  std::thread reader([&] {
    char buf[65536];
    pollfd p{client, POLLIN, 0};
    while (true) {
      const int n = ::poll(&p, 1, 300);
      if (n == 0 && stop) break;
      if (n > 0) {
        const ssize_t got = ::recv(client, buf, sizeof buf, 0);
        if (got <= 0) break;
        json_stream.append(buf, static_cast<std::size_t>(got));
      }
    }
  });
  const E2eRun r = run_vwsim("e2e_gpsd", 7, 120.0, udp_port);
  ::usleep(500000);
  stop = true;
  reader.join();
  ::close(client);
  ::kill(gpsd, SIGTERM);
  ::waitpid(gpsd, nullptr, 0);
  ASSERT_EQ(r.status, 0);

  const auto truth = read_truth(r.out + "/run/truth.csv");
  std::map<std::uint32_t, std::string> id_of_mmsi;
  for (const auto& [key, row] : truth) {
    id_of_mmsi[key.first == "dense_river_1_down.200"
                   ? 211512340u
                   : default_static_data(key.first, test::cargo_type()).mmsi] = key.first;
  }
  std::set<std::uint32_t> vessels;
  int positions = 0;
  std::istringstream lines(json_stream);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != '{') continue;
    const Json m = Json::parse(line);
    if (m["class"] != "AIS") continue;
    const int type = m["type"].get<int>();
    if (type != 1 && type != 3 && type != 18) continue;
    const auto mmsi = m["mmsi"].get<std::uint32_t>();
    ASSERT_TRUE(id_of_mmsi.count(mmsi)) << line;
    // gpsd does not know the reception time: the report's second is unique within the
    // vessel's reports of the last minute, and the run's start is a whole minute.
    const int second = m["second"].get<int>();
    const double lat = m["lat"].get<double>() / 600000.0,
                 lon = m["lon"].get<double>() / 600000.0;  // unscaled
    bool found = false;
    for (long t = second; t <= 120 && !found; t += 60) {
      const auto it = truth.find({id_of_mmsi[mmsi], t});
      if (it == truth.end()) continue;
      found = std::abs(lat - it->second.lat) <= kPosTol_deg &&
              std::abs(lon - it->second.lon) <= kPosTol_deg;
    }
    EXPECT_TRUE(found) << "no true position at second " << second << " for " << line;
    vessels.insert(mmsi);
    ++positions;
  }
  EXPECT_GE(vessels.size(), 50u);
  EXPECT_GT(positions, 500);
  std::printf("  gpsd reported %d positions of %zu vessels\n", positions, vessels.size());
}
