// The DDPG building blocks: exact gradients of any layer stack (checked by
// finite differences), Adam against a hand computation, the soft update,
// the replay ring and the OU process's statistics.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "components/ddpg/adam.h"
#include "components/ddpg/agent.h"
#include "components/ddpg/mlp.h"
#include "components/ddpg/n_step_window.h"
#include "components/ddpg/ou_noise.h"
#include "components/ddpg/replay_buffer.h"
#include "sim/base/eigen_blocking.h"

namespace hydestoc {
namespace {

using MlpD = Mlp<double>;

/// L = sum(c .* y) over a batch, for fixed random c.
double loss(MlpD& net, const MlpD::Matrix& x, const MlpD::Matrix& c) {
  return (net.forward(x).array() * c.array()).sum();
}

TEST(Mlp, GradientsOfEveryParameterAndOfTheInputMatchFiniteDifferences) {
  Rng rng(5);
  MlpD net({4, 6, 5, 2}, {Activation::kRelu, Activation::kSigmoid, Activation::kTanh}, rng, 0.5);
  MlpD::Matrix x(4, 3), c(2, 3);
  for (Eigen::Index i = 0; i < x.size(); ++i)
    x.data()[i] = rng.uniform(-1.0, 1.0);
  for (Eigen::Index i = 0; i < c.size(); ++i)
    c.data()[i] = rng.uniform(-1.0, 1.0);

  loss(net, x, c);
  net.backward(c);
  const MlpD::Matrix dx = net.input_gradient(c);
  const double h = 1e-6;
  int checked = 0;
  auto check = [&](double& p, double analytic) {
    const double keep = p;
    p = keep + h;
    const double up = loss(net, x, c);
    p = keep - h;
    const double down = loss(net, x, c);
    p = keep;
    const double numeric = (up - down) / (2 * h);
    EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::abs(numeric)));
    ++checked;
  };
  for (std::size_t l = 0; l < net.layers().size(); ++l) {
    auto& layer = net.layers()[l];
    const auto grad = net.gradients()[l];
    for (Eigen::Index i = 0; i < layer.w.size(); ++i)
      check(layer.w.data()[i], grad.w.data()[i]);
    for (Eigen::Index i = 0; i < layer.b.size(); ++i)
      check(layer.b.data()[i], grad.b.data()[i]);
  }
  for (Eigen::Index i = 0; i < x.size(); ++i)
    check(x.data()[i], dx.data()[i]);
  EXPECT_EQ(checked, (6 * 4 + 6) + (5 * 6 + 5) + (2 * 5 + 2) + 12);
}

// backward() sets the gradients (a second pass gives the same, not twice
// them: nothing needs zeroing); input_gradient() leaves them alone.
TEST(Mlp, BackwardReplacesTheGradientsAndInputGradientLeavesThem) {
  Rng rng(6);
  MlpD net({3, 5, 2}, {Activation::kTanh, Activation::kIdentity}, rng, 0.5);
  MlpD::Matrix x = MlpD::Matrix::Random(3, 4), c = MlpD::Matrix::Random(2, 4);
  net.forward(x);
  net.backward(c);
  const auto once = net.gradients();
  net.backward(c);
  net.input_gradient(2.0 * c);
  for (std::size_t l = 0; l < once.size(); ++l) {
    EXPECT_EQ(net.gradients()[l].w, once[l].w) << l;
    EXPECT_EQ(net.gradients()[l].b, once[l].b) << l;
  }
}

TEST(Adam, TwoStepsMatchTheHandComputation) {
  Rng rng(1);
  MlpD net({1, 1}, {Activation::kIdentity}, rng, 1.0);
  net.layers()[0].w(0, 0) = 0.5;
  const double lr = 0.1, b1 = 0.9, b2 = 0.999, eps = 1e-8;
  Adam<double> adam(net, AdamSettings{lr, b1, b2, eps});
  net.gradients()[0].w(0, 0) = 2.0;
  adam.step(net);
  // t = 1: the bias-corrected moments are g and g^2, so the step is lr * sign(g).
  EXPECT_NEAR(net.layers()[0].w(0, 0), 0.5 - lr * 2.0 / (2.0 + eps), 1e-15);
  net.gradients()[0].w(0, 0) = 1.0;
  adam.step(net);
  const double m = b1 * (1 - b1) * 2.0 + (1 - b1) * 1.0;
  const double v = b2 * (1 - b2) * 4.0 + (1 - b2) * 1.0;
  const double step = lr * (m / (1 - b1 * b1)) / (std::sqrt(v / (1 - b2 * b2)) + eps);
  EXPECT_NEAR(net.layers()[0].w(0, 0), 0.5 - lr * 2.0 / (2.0 + eps) - step, 1e-12);
}

TEST(Mlp, ANetworkPinsTheCacheSizesEigenBlocksItsProductsBy) {
  // Not this processor's caches (cpuid): the same values on every machine.
  Rng rng(1);
  const Mlp<float> net({4, 8, 2}, {Activation::kRelu, Activation::kTanh}, rng, 0.1);
  EXPECT_EQ(Eigen::l1CacheSize(), kPinnedL1);
  EXPECT_EQ(Eigen::l2CacheSize(), kPinnedL2);
  EXPECT_EQ(Eigen::l3CacheSize(), kPinnedL3);
}

TEST(Mlp, SoftUpdateBlendsEveryParameter) {
  Rng rng(2);
  MlpD a({3, 4, 2}, {Activation::kRelu, Activation::kTanh}, rng, 0.1);
  MlpD b({3, 4, 2}, {Activation::kRelu, Activation::kTanh}, rng, 0.1);
  const MlpD before = a;
  soft_update(a, b, 0.25);
  for (std::size_t l = 0; l < a.layers().size(); ++l) {
    EXPECT_TRUE(a.layers()[l].w.isApprox(0.25 * b.layers()[l].w + 0.75 * before.layers()[l].w));
    EXPECT_TRUE(a.layers()[l].b.isApprox(0.25 * b.layers()[l].b + 0.75 * before.layers()[l].b));
  }
}

TEST(ReplayBuffer, WrapsAroundKeepingTheNewestAndSamplesOnlyThem) {
  ReplayBuffer buffer(2, 1, 3);
  for (int i = 0; i < 5; ++i) {
    buffer.add(Eigen::VectorXf::Constant(2, i), Eigen::VectorXf::Constant(1, i), float(i),
               Eigen::VectorXf::Constant(2, i + 1), i == 4);
  }
  EXPECT_EQ(buffer.size(), 3);
  EXPECT_EQ(buffer.transition(0).reward, 2.0f);  // the oldest kept
  EXPECT_EQ(buffer.transition(0).next_state[0], 3.0f);
  EXPECT_EQ(buffer.transition(2).reward, 4.0f);
  EXPECT_TRUE(buffer.transition(2).done);
  Rng rng(3);
  ReplayBuffer::Batch batch(2, 1, 600);
  buffer.sample(rng, batch);
  std::set<float> seen;
  for (Eigen::Index j = 0; j < 600; ++j) {
    const float r = batch.rewards(0, j);
    seen.insert(r);
    EXPECT_EQ(batch.states(0, j), r);
    EXPECT_EQ(batch.next_states(1, j), r + 1);
    EXPECT_EQ(batch.dones(0, j), r == 4.0f ? 1.0f : 0.0f);
  }
  EXPECT_EQ(seen, (std::set<float>{2.0f, 3.0f, 4.0f}));
}

/// Steps 0..count-1 of an episode: state i, action -i, reward 10^i, next state i + 1.
void fly(NStepWindow& window, ReplayBuffer& replay, int count, bool terminal_end,
         bool truncated_end) {
  for (int i = 0; i < count; ++i) {
    const bool last = i == count - 1;
    window.add(Eigen::VectorXf::Constant(1, float(i)), Eigen::VectorXf::Constant(1, float(-i)),
               std::pow(10.0, i), Eigen::VectorXf::Constant(1, float(i + 1)), last && terminal_end,
               last && truncated_end, replay);
  }
}

TEST(NStepWindow, EachTransitionSumsNDiscountedRewardsAndEndsNStepsOn) {
  NStepWindow window(1, 1, 3, 0.5);
  ReplayBuffer replay(1, 1, 100);
  fly(window, replay, 6, true, false);
  ASSERT_EQ(replay.size(), 6);  // a real end flushes the window
  // Steps 0..3 have three steps ahead: r_t + 0.5 r_t+1 + 0.25 r_t+2, to state t + 3.
  for (int t = 0; t < 4; ++t) {
    const ReplayBuffer::Transition tr = replay.transition(t);
    EXPECT_EQ(tr.state[0], float(t));
    EXPECT_EQ(tr.action[0], float(-t));
    EXPECT_EQ(tr.reward, float(31.0 * std::pow(10.0, t)));  // 10^t (1 + 5 + 25)
    EXPECT_EQ(tr.next_state[0], float(t + 3));
    EXPECT_EQ(tr.done, t == 3);  // step 3's third step is the last
  }
  EXPECT_EQ(replay.transition(1).reward, 10.0f + 50.0f + 250.0f);
  // The last two end the episode with the rewards left, no bootstrap.
  EXPECT_EQ(replay.transition(4).reward, 10000.0f + 0.5f * 100000.0f);
  EXPECT_EQ(replay.transition(5).reward, 100000.0f);
  for (int i = 3; i < 6; ++i) {
    EXPECT_TRUE(replay.transition(i).done);
    EXPECT_EQ(replay.transition(i).next_state[0], 6.0f);
  }
}

TEST(NStepWindow, AnEpisodeShorterThanNEndsWithWhatItHad) {
  NStepWindow window(1, 1, 3, 0.5);
  ReplayBuffer replay(1, 1, 100);
  fly(window, replay, 2, true, false);
  ASSERT_EQ(replay.size(), 2);
  EXPECT_EQ(replay.transition(0).reward, 1.0f + 0.5f * 10.0f);
  EXPECT_EQ(replay.transition(1).reward, 10.0f);
  EXPECT_TRUE(replay.transition(0).done);
  EXPECT_EQ(replay.transition(0).next_state[0], 2.0f);
  fly(window, replay, 2, false, true);  // truncated before the window filled: nothing
  EXPECT_EQ(replay.size(), 2);
  fly(window, replay, 3, false, false);  // and the next episode starts afresh
  ASSERT_EQ(replay.size(), 3);
  EXPECT_EQ(replay.transition(2).reward, 1.0f + 0.5f * 10.0f + 0.25f * 100.0f);
}

TEST(NStepWindow, ATruncationDropsWhatCannotBeBootstrapped) {
  NStepWindow window(1, 1, 3, 0.5);
  ReplayBuffer replay(1, 1, 100);
  fly(window, replay, 6, false, true);
  EXPECT_EQ(replay.size(), 4);  // steps 0..3; 4 and 5 lack their third step
  EXPECT_EQ(replay.transition(3).next_state[0], 6.0f);
  EXPECT_FALSE(replay.transition(3).done);
  fly(window, replay, 3, false, false);  // the next episode: nothing of the last mixes in
  ASSERT_EQ(replay.size(), 5);
  EXPECT_EQ(replay.transition(4).state[0], 0.0f);
  EXPECT_EQ(replay.transition(4).reward, 1.0f + 0.5f * 10.0f + 0.25f * 100.0f);
}

TEST(NStepWindow, OneStepIsTheOneStepTransitionBitForBit) {
  NStepWindow one(1, 1, 1, 0.5);
  ReplayBuffer single(1, 1, 100);
  ReplayBuffer direct(1, 1, 100);
  const double rewards[] = {-0.0, 0.1, -3.7e-5};
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXf s = Eigen::VectorXf::Constant(1, float(i));
    const Eigen::VectorXf a = Eigen::VectorXf::Constant(1, float(-i));
    const Eigen::VectorXf next = Eigen::VectorXf::Constant(1, float(i + 1));
    one.add(s, a, rewards[i], next, i == 2, false, single);
    direct.add(s, a, float(rewards[i]), next, i == 2);
  }
  ASSERT_EQ(single.size(), 3);
  for (int i = 0; i < 3; ++i) {
    const float r = single.transition(i).reward;
    const float d = direct.transition(i).reward;
    EXPECT_EQ(std::memcmp(&r, &d, sizeof r), 0) << i;  // -0.0 stays -0.0
    EXPECT_EQ(single.transition(i).next_state[0], float(i + 1));
    EXPECT_EQ(single.transition(i).done, i == 2);
  }
}

TEST(OuNoise, MeanAndVarianceMatchTheStationaryProcess) {
  OuNoise noise(1, OuSettings{0.15, 0.2, 1.0, 0.0});
  Rng rng(4);
  for (int i = 0; i < 1000; ++i)
    noise.sample(rng);  // burn in
  double sum = 0.0, sq = 0.0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x = noise.sample(rng)[0];
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(noise.stationary_variance(), 0.04 / (1.0 - 0.85 * 0.85), 1e-12);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, noise.stationary_variance(), 0.03 * noise.stationary_variance());
}

TEST(ShrinkNoise, TheOriginalsExplorationHasMeanKeepTimesActionAndItsSigma) {
  Rng rng(9);
  const ShrinkNoiseSettings settings;  // 0.8, 0.4
  double sum = 0.0, sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXf a = Eigen::VectorXf::Constant(1, 0.5f);
    shrink_and_perturb(a, settings, rng);
    sum += a[0];
    sq += a[0] * a[0];
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.4, 0.005);
  EXPECT_NEAR(var, 0.16, 0.02 * 0.16);
}

/// A fixed batch of random transitions.
ReplayBuffer::Batch random_batch(int state_size, int action_size, int n, Rng& rng) {
  ReplayBuffer::Batch b(state_size, action_size, n);
  for (auto* m : {&b.states, &b.actions, &b.rewards, &b.next_states}) {
    for (Eigen::Index i = 0; i < m->size(); ++i)
      m->data()[i] = float(rng.uniform(-1.0, 1.0));
  }
  for (Eigen::Index j = 0; j < n; ++j)
    b.dones(0, j) = j % 10 == 0 ? 1.0f : 0.0f;
  return b;
}

/// The critic's loss after 300 more updates on one batch, over its first.
float critic_loss_ratio(DdpgAgent& agent, const ReplayBuffer::Batch& batch) {
  const float first = agent.update(batch).critic_loss;
  float last = first;
  for (int i = 0; i < 300; ++i)
    last = agent.update(batch).critic_loss;
  return last / first;
}

TEST(DdpgAgent, CriticFitsTheTdTargetsOfAFixedBatch) {
  Rng rng(7);
  DdpgSettings s;
  s.batch = 32;
  DdpgAgent agent(3, 2, s, rng);
  const ReplayBuffer::Batch batch = random_batch(3, 2, 32, rng);
  EXPECT_LT(critic_loss_ratio(agent, batch), 0.1f);
}

TEST(DdpgAgent, ActorStepRaisesTheCriticsValueOfItsActions) {
  Rng rng(8);
  DdpgSettings s;
  s.batch = 32;
  s.critic_learning_rate = 0.0;  // hold the critic, so only the actor moves
  s.tau = 0.0;
  DdpgAgent agent(3, 2, s, rng);
  const ReplayBuffer::Batch batch = random_batch(3, 2, 32, rng);
  const float before = agent.update(batch).actor_loss;
  float after = before;
  for (int i = 0; i < 50; ++i)
    after = agent.update(batch).actor_loss;
  EXPECT_LT(after, before);  // actor loss is -mean Q
}

TEST(DdpgAgent, SameSeedGivesTheSameBits) {
  auto train = [] {
    Rng rng(9);
    DdpgSettings s;
    s.batch = 16;
    DdpgAgent agent(3, 2, s, rng);
    const ReplayBuffer::Batch batch = random_batch(3, 2, 16, rng);
    for (int i = 0; i < 20; ++i)
      agent.update(batch);
    return agent.actor().layers()[0].w;
  };
  EXPECT_EQ(train(), train());
}

TEST(DdpgAgent, Td3CriticFitsAndItsActorMovesEverySecondUpdate) {
  Rng rng(10);
  DdpgSettings s = td3(DdpgSettings{});
  s.batch = 32;
  DdpgAgent agent(3, 2, s, rng);
  ASSERT_EQ(agent.networks().size(), 6u);  // the twin critic and its target
  const ReplayBuffer::Batch batch = random_batch(3, 2, 32, rng);
  const Eigen::MatrixXf start = agent.actor().layers()[0].w;
  agent.update(batch);
  EXPECT_EQ(agent.actor().layers()[0].w, start);  // delayed: the critics only
  agent.update(batch);
  EXPECT_NE(agent.actor().layers()[0].w, start);
  // The TD targets move with the smoothing noise, so the loss falls, not to 0.
  EXPECT_LT(critic_loss_ratio(agent, batch), 0.3f);
}

TEST(DdpgAgent, Td3SameSeedGivesTheSameBitsAndACheckpointGoesOnAlike) {
  DdpgSettings s = td3(DdpgSettings{});
  s.batch = 16;
  const auto train = [&](int first, int second, bool restore) {
    Rng rng(11);
    DdpgAgent agent(3, 2, s, rng);
    const ReplayBuffer::Batch batch = random_batch(3, 2, 16, rng);
    for (int i = 0; i < first; ++i)
      agent.update(batch);
    // What a checkpoint carries, into an agent built afresh: every network and
    // optimiser, and (or not) the update count and the smoothing stream.
    Rng other(12);
    DdpgAgent resumed(3, 2, s, other);
    for (std::size_t n = 0; n < agent.networks().size(); ++n)
      resumed.networks()[n]->layers() = agent.networks()[n]->layers();
    for (std::size_t n = 0; n < agent.optimisers().size(); ++n) {
      Adam<float>& from = *agent.optimisers()[n];
      Adam<float>& to = *resumed.optimisers()[n];
      to.first_moments() = from.first_moments();
      to.second_moments() = from.second_moments();
      to.set_steps(from.steps());
    }
    if (restore)
      resumed.restore(agent.updates(), agent.noise_state());
    for (int i = 0; i < second; ++i)
      resumed.update(batch);
    return resumed.actor().layers()[0].w;
  };
  EXPECT_EQ(train(20, 0, true), train(20, 0, true));
  EXPECT_EQ(train(7, 13, true), train(20, 0, true));
  // Without the count and the stream the delay and the noise go otherwise.
  EXPECT_NE(train(7, 13, false), train(20, 0, true));
}

}  // namespace
}  // namespace hydestoc
