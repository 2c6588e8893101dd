// Benchmarks of the DDPG agent (not tests): full updates per second (sample
// a batch, critic TD step, actor policy-gradient step, both soft updates,
// Adam; float32) for both profiles and batch sizes, and single-state
// inference of the actor.

#include <benchmark/benchmark.h>

#include "components/ddpg/agent.h"
#include "components/ddpg/policy.h"
#include "tuning/training/trainer.h"

namespace hydestoc {
namespace {

void BM_DdpgUpdate(benchmark::State& st, const char* profile) {
  DdpgSettings s = trainer_profile(profile).agent;
  s.batch = static_cast<int>(st.range(0));
  Rng rng(1);
  DdpgAgent agent(kPolicyStateSize, kPolicyActionSize, s, rng);
  ReplayBuffer replay(kPolicyStateSize, kPolicyActionSize, 10000);
  for (int i = 0; i < 10000; ++i) {
    replay.add(Eigen::VectorXf::Random(kPolicyStateSize), Eigen::VectorXf::Random(3),
               float(rng.uniform(-1, 1)), Eigen::VectorXf::Random(kPolicyStateSize), i % 50 == 0);
  }
  ReplayBuffer::Batch batch(kPolicyStateSize, kPolicyActionSize, s.batch);
  for (auto _ : st) {
    replay.sample(rng, batch);
    benchmark::DoNotOptimize(agent.update(batch));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK_CAPTURE(BM_DdpgUpdate, small, "small")->Arg(64)->Arg(100);
BENCHMARK_CAPTURE(BM_DdpgUpdate, paper, "paper")->Arg(64)->Arg(100);

void BM_ActorInference(benchmark::State& st, const char* profile) {
  const DdpgSettings s = trainer_profile(profile).agent;
  Rng rng(2);
  DdpgAgent agent(kPolicyStateSize, kPolicyActionSize, s, rng);
  Eigen::MatrixXf state = Eigen::MatrixXf::Random(kPolicyStateSize, 1);
  for (auto _ : st)
    benchmark::DoNotOptimize(agent.act(state).data());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK_CAPTURE(BM_ActorInference, small, "small");
BENCHMARK_CAPTURE(BM_ActorInference, paper, "paper");

}  // namespace
}  // namespace hydestoc

BENCHMARK_MAIN();
