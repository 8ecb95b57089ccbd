// Tests for sim/src/stream/message_stream.cpp and its broadcast queue (broadcast_queue.h), the
// fan-out: every sink gets the same stream in order; a throwing sink is isolated; costs are
// counted per sink; an out-of-order stream is a harness bug.
#include "rvio/sim/stream/message_stream.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "../../sim/src/stream/broadcast_queue.h"  // private; its batched wake-ups tested directly

namespace rvio::sim {
namespace {

struct Recorder : MessageSink {
  std::vector<std::string> seen;
  int throw_at_image = -1;
  void onImu(const ImuSample& m) override { seen.push_back("imu" + std::to_string(m.t_ns)); }
  void onImage(const Image& m) override {
    if (throw_at_image == static_cast<int>(seen.size())) throw std::runtime_error("boom");
    seen.push_back("img" + std::to_string(m.t_ns));
  }
  void onRadar(const RadarScan& m) override { seen.push_back("rad" + std::to_string(m.t_ns)); }
};

ImuSample imu(TimeNs t) {
  ImuSample s;
  s.t_ns = t;
  return s;
}
Image image(TimeNs t) {
  Image i;
  i.t_ns = t;
  return i;
}
RadarScan scan(TimeNs t, TimeNs chirp) {
  RadarScan s;
  s.t_ns = t;
  s.chirp_duration_ns = chirp;
  return s;
}

TEST(MessageStream, RadarArrivesAtMidChirp) {
  EXPECT_EQ(arrivalNs(scan(100, 40)), 120);
  EXPECT_EQ(arrivalNs(imu(7)), 7);
  EXPECT_EQ(arrivalNs(image(9)), 9);
}

TEST(MessageStream, EverySinkSeesTheSameStream) {
  MessageFanOut fan;
  Recorder a, b;
  fan.add("a", &a);
  fan.add("b", &b);
  fan.onImu(imu(0));
  fan.onImage(image(0));
  fan.onRadar(scan(-10, 20));  // arrives at 0, after the image at 0
  fan.onImu(imu(5));
  EXPECT_EQ(a.seen, (std::vector<std::string>{"imu0", "img0", "rad-10", "imu5"}));
  EXPECT_EQ(a.seen, b.seen);
  EXPECT_EQ(fan.stats("a").images, 1u);
  EXPECT_EQ(fan.stats("a").radar_scans, 1u);
  EXPECT_EQ(fan.stats("b").imu_samples, 2u);
  EXPECT_EQ(fan.messages(), 4u);
  EXPECT_GE(fan.stats("a").image_cpu_ns, 0);
}

TEST(MessageStream, OutOfOrderIsAHarnessBug) {
  MessageFanOut fan;
  fan.onImu(imu(10));
  EXPECT_THROW(fan.onImu(imu(9)), std::logic_error);
  MessageFanOut same_time;
  same_time.onRadar(scan(0, 20));          // arrival 10, rank radar
  EXPECT_THROW(same_time.onImu(imu(10)), std::logic_error);  // IMU must come before at equal time
}

TEST(MessageStream, AThrowingSinkFailsAloneWithItsReason) {
  MessageFanOut fan;
  Recorder bad, good;
  bad.throw_at_image = 1;
  fan.add("bad", &bad);
  fan.add("good", &good);
  fan.onImu(imu(0));
  fan.onImage(image(1));
  fan.onImu(imu(2));
  EXPECT_TRUE(fan.stats("bad").failed);
  EXPECT_EQ(fan.stats("bad").failure, "boom");
  EXPECT_EQ(bad.seen.size(), 1u);  // nothing after the failure
  EXPECT_FALSE(fan.stats("good").failed);
  EXPECT_EQ(good.seen.size(), 3u);
  EXPECT_THROW(fan.stats("nobody"), std::out_of_range);
}

// A stream far longer than the workers' queue (256 messages), with one slow sink, so the producer
// waits for the slowest worker; every sink must still see exactly the stream, in order, whatever
// the number of threads (0: the caller's thread delivers).
class MessageStreamThreads : public ::testing::TestWithParam<int> {};

TEST_P(MessageStreamThreads, WorkerThreadsDeliverTheSameStreamToEverySink) {
  const int threads = GetParam();
  MessageFanOut fan(threads);
  EXPECT_EQ(fan.workerThreads(), threads);
  Recorder sinks[3];
  sinks[2].throw_at_image = 116;  // at the image of t = 100 (115 messages before, imu 100): alone
  for (int i = 0; i < 3; ++i) fan.add("s" + std::to_string(i), &sinks[i]);
  std::vector<std::string> stream;  // what was sent, in order
  for (TimeNs t = 0; t < 1000; ++t) {
    fan.onImu(imu(t));
    stream.push_back("imu" + std::to_string(t));
    if (t % 10 == 0) {
      fan.onImage(image(t));
      stream.push_back("img" + std::to_string(t));
    }
    if (t % 20 == 5) {
      fan.onRadar(scan(t, 0));
      stream.push_back("rad" + std::to_string(t));
    }
  }
  if (threads > 0) {
    EXPECT_TRUE(fan.running());
    EXPECT_THROW(fan.stats(), std::logic_error);
  }
  fan.finish();
  EXPECT_FALSE(fan.running());
  EXPECT_THROW(fan.onImu(imu(2000)), std::logic_error);  // nothing after finish()
  EXPECT_EQ(stream.size(), 1000u + 100u + 50u);
  EXPECT_EQ(sinks[0].seen, stream);
  EXPECT_EQ(sinks[1].seen, stream);
  EXPECT_EQ(sinks[2].seen.size(), 116u);
  EXPECT_TRUE(fan.stats("s2").failed);
  EXPECT_EQ(fan.stats("s2").failure, "boom");
  EXPECT_EQ(fan.stats("s1").images, 100u);
  EXPECT_EQ(fan.stats("s1").radar_scans, 50u);
  EXPECT_EQ(fan.messages(), 1150u);
}

INSTANTIATE_TEST_SUITE_P(Threads,
                         MessageStreamThreads,
                         ::testing::Values(0, 1, 2, 3, 8),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == 0 ? std::string("CallersThread")
                                                  : std::to_string(info.param) + "Workers";
                         });

// The queue under the worker threads, at capacities where batching degenerates (1, 2, 5) and at
// the fan-out's (256): every consumer reads every message in order, including a slow one and one
// that finishes its work instantly (it runs dry and sleeps for batches), and nothing deadlocks at
// the stream's end however many messages are still short of a batch.
class BroadcastQueueSize : public ::testing::TestWithParam<std::tuple<size_t, int>> {};

TEST_P(BroadcastQueueSize, DeliversEveryMessageToEveryConsumerInOrder) {
  const auto [capacity, messages] = GetParam();
  BroadcastQueue q(capacity, 3);
  std::vector<std::vector<TimeNs>> got(3);
  std::vector<std::thread> consumers;
  for (size_t c = 0; c < 3; ++c) {
    consumers.emplace_back([&, c] {
      int n = 0;
      while (const Message* m = q.next(c)) {
        got[c].push_back(std::get<ImuSample>(*m).t_ns);
        if (c == 2 && ++n % 97 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
        q.release(c);
      }
    });
  }
  for (int t = 0; t < messages; ++t) q.push(Message(imu(t)));
  q.close();
  for (std::thread& t : consumers) t.join();
  for (size_t c = 0; c < 3; ++c) {
    ASSERT_EQ(got[c].size(), static_cast<size_t>(messages)) << "consumer " << c;
    for (int t = 0; t < messages; ++t) ASSERT_EQ(got[c][t], t) << "consumer " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(CapacitiesAndLengths,
                         BroadcastQueueSize,
                         ::testing::Combine(::testing::Values<size_t>(1, 2, 5, 256),
                                            ::testing::Values(0, 1, 31, 1000)),
                         [](const ::testing::TestParamInfo<std::tuple<size_t, int>>& info) {
                           return "Capacity" + std::to_string(std::get<0>(info.param)) +
                                  "Messages" + std::to_string(std::get<1>(info.param));
                         });

TEST(MessageStream, WorkersStopWhenTheFanOutIsDestroyedMidStream) {
  Recorder sink;
  {
    MessageFanOut fan(2);
    fan.add("a", &sink);
    for (TimeNs t = 0; t < 600; ++t) fan.onImu(imu(t));
    EXPECT_THROW(fan.add("late", &sink), std::logic_error);
  }  // the destructor drains the queue and joins (e.g. a replay stopped by a bad image)
  EXPECT_EQ(sink.seen.size(), 600u);
  EXPECT_THROW(MessageFanOut(-1), std::invalid_argument);
}

TEST(MessageStream, ThreadCpuTimeAdvancesWithWork) {
  const int64_t t0 = threadCpuNs();
  volatile double x = 0;
  for (int i = 0; i < 2'000'000; ++i) x = x + 1e-9 * i;
  EXPECT_GT(threadCpuNs(), t0);
}

}  // namespace
}  // namespace rvio::sim
