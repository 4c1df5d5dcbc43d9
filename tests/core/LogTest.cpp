// The log sink: dropped by default, delivered whole to the installed sink, from any thread.
#include "hv/core/Log.h"

#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

// Restores the sink a test replaced, so that tests do not leak sinks into each other.
class SinkScope {
 public:
  explicit SinkScope(hv::Log::Sink sink) : previous_(hv::Log::setSink(std::move(sink))) {}
  ~SinkScope() { hv::Log::setSink(std::move(previous_)); }

 private:
  hv::Log::Sink previous_;
};

}  // namespace

TEST(Log, WithoutASinkMessagesAreDropped) {
  SinkScope none{hv::Log::Sink()};
  EXPECT_NO_THROW(hv::Log::warning("nobody hears this"));
}

TEST(Log, TheSinkGetsLevelAndMessage) {
  std::vector<std::pair<hv::LogLevel, std::string>> got;
  SinkScope scope([&](hv::LogLevel level, const std::string& message) { got.emplace_back(level, message); });
  hv::Log::info("one");
  hv::Log::warning("two");
  hv::Log::write(hv::LogLevel::Info, "three");
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], std::make_pair(hv::LogLevel::Info, std::string("one")));
  EXPECT_EQ(got[1], std::make_pair(hv::LogLevel::Warning, std::string("two")));
  EXPECT_EQ(got[2], std::make_pair(hv::LogLevel::Info, std::string("three")));
  EXPECT_EQ(hv::logLevelName(hv::LogLevel::Warning), "warning");
  EXPECT_EQ(hv::logLevelName(hv::LogLevel::Info), "info");
}

TEST(Log, SetSinkGivesBackThePreviousOne) {
  int first = 0, second = 0;
  SinkScope scope([&](hv::LogLevel, const std::string&) { ++first; });
  hv::Log::Sink previous = hv::Log::setSink([&](hv::LogLevel, const std::string&) { ++second; });
  hv::Log::info("to the second");
  hv::Log::setSink(std::move(previous));
  hv::Log::info("to the first again");
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 1);
}

TEST(Log, MessagesFromManyThreadsAllArriveWhole) {
  std::vector<std::string> got;  // the sink's calls are serialised: no lock needed here
  SinkScope scope([&](hv::LogLevel, const std::string& message) { got.push_back(message); });
  constexpr int kThreads = 4, kEach = 500;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([t] {
      for (int i = 0; i < kEach; ++i) hv::Log::info("thread " + std::to_string(t) + " message " + std::to_string(i));
    });
  }
  for (std::thread& t : threads) t.join();
  ASSERT_EQ(got.size(), static_cast<size_t>(kThreads * kEach));
  for (const std::string& m : got) EXPECT_EQ(m.rfind("thread ", 0), 0u) << m;
}
