// The Q-network of Fig. 6 and the Double-DQN update: shapes, TD targets (Eq. 6 and 7) on hand-made numbers,
// terminal versus truncated bootstrapping, the target sync, epsilon-greedy acting, loss and clipping.
#include <gtest/gtest.h>

#include <array>

#include "snake_ddqn/agent/ddqn_agent.h"
#include "snake_ddqn/rl/task/state_encoding.h"
#include "snake_ddqn/agent/torch_threads.h"

namespace snake_ddqn
{
namespace
{
class DdqnAgentTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite() { configureTorchThreads(1, 1); }
  void SetUp() override { torch::manual_seed(42); }
};

Transition transition(int s, int a, float r, int next, std::uint8_t flags)
{
  Transition t;
  t.state = Observation(s);
  t.action = static_cast<std::int8_t>(a);
  t.reward = r;
  t.next_state = Observation(next);
  t.flags = flags;
  return t;
}

torch::Tensor input(int bin)
{
  const auto s = encodeState(bin);
  return torch::from_blob(const_cast<float*>(s.data()), { 1, 1, kStateRows, kStateBins }, torch::kFloat32).clone();
}

// Q(s, .) of a network for one bin, evaluated directly on the encoded 6 x 121 input.
std::array<float, 3> q(QNetworkImpl& net, int bin)
{
  torch::NoGradGuard no_grad;
  const torch::Tensor out = net.forward(input(bin)).contiguous();
  return { out[0][0].item<float>(), out[0][1].item<float>(), out[0][2].item<float>() };
}

int argmax(const std::array<float, 3>& v)
{
  int best = 0;
  for (int a = 1; a < 3; ++a)
    if (v[a] > v[best])
      best = a;
  return best;
}

double gradNorm(QNetworkImpl& net)
{
  double sum = 0.0;
  for (const auto& p : net.parameters())
    if (p.grad().defined())
      sum += p.grad().pow(2).sum().item<double>();
  return std::sqrt(sum);
}

TEST_F(DdqnAgentTest, NetworkShapesAreFig6)
{
  const NetworkShape shape = networkShapeOf(NetworkConfig(), 3);
  EXPECT_EQ(shape.flattenSize(), 5760);
  QNetwork net(shape);
  const torch::Tensor x = torch::rand({ 5, 1, 6, 121 });
  const torch::Tensor f = net->features(x);
  EXPECT_EQ(f.sizes(), (std::vector<int64_t>{ 5, 32, 3, 60 }));
  EXPECT_EQ(f.flatten(1).size(1), 5760);
  EXPECT_EQ(net->forward(x).sizes(), (std::vector<int64_t>{ 5, 3 }));
  EXPECT_EQ(net->conv->weight.sizes(), (std::vector<int64_t>{ 32, 1, 2, 2 }));
  EXPECT_EQ(net->fc1->weight.sizes(), (std::vector<int64_t>{ 64, 5760 }));
  EXPECT_EQ(net->fc2->weight.sizes(), (std::vector<int64_t>{ 3, 64 }));
  int64_t count = 0;
  for (const auto& p : net->parameters())
    count += p.numel();
  EXPECT_EQ(count, (32 * 4 + 32) + (5760 * 64 + 64) + (64 * 3 + 3));
  EXPECT_GE(f.min().item<float>(), 0.0f);  // ReLU after the convolution
  EXPECT_EQ(shape.describe(), "input 1@6x121, conv 32 k2 s2 -> 32@3x60 (flatten 5760), fc 64, 3 actions");
}

TEST_F(DdqnAgentTest, RowReplicatedForwardIsTheFig6Forward)
{
  // The agent's fast path (one conv row, fc1 folded over the 3 identical rows) against the plain Conv2d +
  // flatten-5760 forward, on all 121 encoded states: same Q-values and the same gradients.
  for (int variant = 0; variant < 2; ++variant)
  {
    NetworkConfig config;
    if (variant == 1)
    {
      config.conv_channels = 8;
      config.kernel_size = 3;
      config.stride = 1;  // overlapping windows, 4 output rows
      config.hidden_units = 16;
    }
    const NetworkShape shape = networkShapeOf(config, 3);
    QNetwork net(shape);
    {
      torch::NoGradGuard no_grad;
      for (auto& p : net->parameters())
        p.uniform_(-0.3, 0.3);  // non-zero biases too
    }
    torch::Tensor full = torch::empty({ kStateBins, 1, kStateRows, kStateBins });
    for (int bin = 0; bin < kStateBins; ++bin)
      full[bin].copy_(input(bin)[0]);
    const torch::Tensor rows = full.narrow(2, 0, shape.kernel_size).contiguous();
    const torch::Tensor weights = torch::rand({ kStateBins, 3 });

    net->zero_grad();
    const torch::Tensor q_full = net->forward(full);
    (q_full * weights).sum().backward();
    std::vector<torch::Tensor> grads_full;
    for (auto& p : net->parameters())
      grads_full.push_back(p.grad().clone());

    net->zero_grad();
    const torch::Tensor q_fast = net->forwardRowReplicated(rows);
    (q_fast * weights).sum().backward();
    EXPECT_TRUE(torch::allclose(q_fast, q_full, 1e-5, 1e-5)) << "variant " << variant;
    std::size_t i = 0;
    for (auto& p : net->parameters())
      EXPECT_TRUE(torch::allclose(p.grad(), grads_full[i++], 1e-4, 1e-5)) << "variant " << variant;
  }
}

TEST_F(DdqnAgentTest, KerasInitialisation)
{
  QNetwork net(networkShapeOf(NetworkConfig(), 3));
  EXPECT_EQ(net->conv->bias.abs().max().item<float>(), 0.0f);
  EXPECT_EQ(net->fc1->bias.abs().max().item<float>(), 0.0f);
  EXPECT_EQ(net->fc2->bias.abs().max().item<float>(), 0.0f);
  const double fc1_limit = std::sqrt(6.0 / (5760 + 64));
  EXPECT_LE(net->fc1->weight.abs().max().item<double>(), fc1_limit);
  EXPECT_GT(net->fc1->weight.abs().max().item<double>(), 0.9 * fc1_limit);
  const double conv_limit = std::sqrt(6.0 / (4 + 4 * 32));
  EXPECT_LE(net->conv->weight.abs().max().item<double>(), conv_limit);
}

TEST_F(DdqnAgentTest, DoubleDqnAndDqnTargetsByHand)
{
  // Two transitions where the online net's argmax differs from the target net's.
  const torch::Tensor rewards = torch::tensor({ 1.0f, -1.0f, 2.0f });
  const torch::Tensor terminated = torch::tensor({ 0.0f, 0.0f, 1.0f });
  const torch::Tensor q_online = torch::tensor({ { 1.0f, 5.0f, 2.0f }, { 3.0f, 0.0f, 4.0f }, { 9.0f, 0.0f, 0.0f } });
  const torch::Tensor q_target = torch::tensor({ { 10.0f, 2.0f, 30.0f }, { 7.0f, 8.0f, 1.0f }, { 5.0f, 6.0f, 7.0f } });
  // Eq. 7: row 0: online argmax = 1, target value 2 -> 1 + 0.98 * 2 = 2.96;
  //        row 1: online argmax = 2, target value 1 -> -1 + 0.98 * 1 = -0.02; row 2 terminal -> 2.
  const torch::Tensor ddqn = tdTargets(TargetType::DOUBLE_DQN, 0.98, rewards, terminated, q_online, q_target);
  EXPECT_NEAR(ddqn[0].item<float>(), 2.96f, 1e-6);
  EXPECT_NEAR(ddqn[1].item<float>(), -0.02f, 1e-6);
  EXPECT_EQ(ddqn[2].item<float>(), 2.0f);
  // Eq. 6: row 0: max target 30 -> 1 + 29.4 = 30.4; row 1: max 8 -> -1 + 7.84 = 6.84; row 2 terminal -> 2.
  const torch::Tensor dqn = tdTargets(TargetType::DQN, 0.98, rewards, terminated, q_online, q_target);
  EXPECT_NEAR(dqn[0].item<float>(), 30.4f, 1e-5);
  EXPECT_NEAR(dqn[1].item<float>(), 6.84f, 1e-5);
  EXPECT_EQ(dqn[2].item<float>(), 2.0f);
  // gamma 0: the reward alone.
  const torch::Tensor myopic = tdTargets(TargetType::DOUBLE_DQN, 0.0, rewards, terminated, q_online, q_target);
  EXPECT_TRUE(torch::equal(myopic, rewards));
}

TEST_F(DdqnAgentTest, TerminatedZeroesTheBootstrapTruncatedDoesNot)
{
  AgentConfig config;
  DdqnAgent agent(config, 3);
  // Make the target net differ from the online net, so that Eq. 7 is observable.
  const std::vector<Transition> warm = { transition(10, 0, 5.0f, 11, 0), transition(90, 2, -3.0f, 80, 0) };
  for (int i = 0; i < 20; ++i)
    agent.trainOn(warm);
  const int next = 20;
  const float r = -2.0f;
  const std::vector<Transition> batch = { transition(10, 1, r, next, kTerminated),
                                          transition(10, 1, r, next, kTruncated),
                                          transition(10, 1, r, next, 0),
                                          transition(10, 1, r, next, kTerminated | kTruncated) };
  const torch::Tensor y = agent.targets(batch);
  const auto q_online = q(agent.online(), next);
  const auto q_target = q(agent.target(), next);
  const float bootstrap = r + 0.98f * q_target[argmax(q_online)];
  EXPECT_EQ(y[0].item<float>(), r);  // terminal: exactly the reward
  EXPECT_NEAR(y[1].item<float>(), bootstrap, 1e-5);  // time limit: still bootstraps
  EXPECT_NEAR(y[2].item<float>(), bootstrap, 1e-5);
  EXPECT_EQ(y[3].item<float>(), r);
  EXPECT_NE(y[1].item<float>(), r);
}

TEST_F(DdqnAgentTest, AgentTargetsFollowTheConfiguredEquation)
{
  AgentConfig double_config;
  AgentConfig dqn_config;
  dqn_config.target = TargetType::DQN;
  torch::manual_seed(7);
  DdqnAgent ddqn(double_config, 3);
  torch::manual_seed(7);
  DdqnAgent dqn(dqn_config, 3);
  // Train both identically, so that online and target nets disagree, then sync nothing.
  std::vector<Transition> warm;
  for (int s = 0; s < 121; s += 5)
    warm.push_back(transition(s, s % 3, static_cast<float>(s % 7) - 3.0f, (s + 13) % 121, 0));
  for (int i = 0; i < 30; ++i)
  {
    ddqn.trainOn(warm);
    dqn.trainOn(warm);
  }
  std::vector<Transition> batch;
  for (int next = 0; next < 121; ++next)
    batch.push_back(transition(0, 0, 1.0f, next, 0));
  const torch::Tensor y_ddqn = ddqn.targets(batch);
  const torch::Tensor y_dqn = dqn.targets(batch);
  int differing = 0;
  for (int next = 0; next < 121; ++next)
  {
    const auto qo = q(ddqn.online(), next);
    const auto qt = q(ddqn.target(), next);
    EXPECT_NEAR(y_ddqn[next].item<float>(), 1.0f + 0.98f * qt[argmax(qo)], 1e-5) << "bin " << next;
    const auto qt_dqn = q(dqn.target(), next);
    EXPECT_NEAR(y_dqn[next].item<float>(), 1.0f + 0.98f * *std::max_element(qt_dqn.begin(), qt_dqn.end()), 1e-5);
    if (std::abs(y_ddqn[next].item<float>() - y_dqn[next].item<float>()) > 1e-6)
      ++differing;
  }
  EXPECT_GT(differing, 0) << "the test batch must contain next states where Eq. 6 and Eq. 7 differ";
}

TEST_F(DdqnAgentTest, TargetNetChangesOnlyOnSync)
{
  DdqnAgent agent(AgentConfig(), 3);
  const auto target_before = q(agent.target(), 33);
  EXPECT_EQ(q(agent.online(), 33), target_before);  // starts as a copy
  const std::vector<Transition> batch = { transition(33, 0, 10.0f, 34, kTerminated) };
  for (int i = 0; i < 10; ++i)
    agent.trainOn(batch);
  EXPECT_NE(q(agent.online(), 33), target_before);
  EXPECT_EQ(q(agent.target(), 33), target_before);
  agent.syncTarget();
  EXPECT_EQ(q(agent.target(), 33), q(agent.online(), 33));
  for (const auto& p : agent.target().parameters())
    EXPECT_FALSE(p.requires_grad());
  // The sync copies values: training the online net further leaves the target alone.
  const auto synced = q(agent.target(), 33);
  agent.trainOn(batch);
  EXPECT_EQ(q(agent.target(), 33), synced);
}

TEST_F(DdqnAgentTest, EpsilonGreedyActing)
{
  DdqnAgent agent(AgentConfig(), 3);
  std::mt19937_64 rng(1);
  for (int bin = 0; bin < 121; bin += 10)
  {
    double max_q = 0.0;
    EXPECT_EQ(agent.act(Observation(bin), 0.0, rng, &max_q), agent.greedyAction(Observation(bin)));
    std::vector<float> values;
    agent.qValues(Observation(bin), values);
    EXPECT_FLOAT_EQ(static_cast<float>(max_q), *std::max_element(values.begin(), values.end()));
  }
  std::array<int, 3> counts{};
  for (int i = 0; i < 3000; ++i)
    ++counts[agent.act(Observation(60), 1.0, rng)];
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_GT(counts[a], 900) << "action " << a;
    EXPECT_LT(counts[a], 1100) << "action " << a;
  }
  EXPECT_THROW(agent.greedyAction(Observation(121)), std::out_of_range);
  EXPECT_THROW(agent.greedyAction(Observation{ 1, 2 }), std::out_of_range);  // the paper's task has one code
}

TEST_F(DdqnAgentTest, UpdateMatchesAPlainLibtorchImplementation)
{
  // The agent's update (distinct-bin batches, row-replicated forward, cached target Q-table, fused Adam)
  // against the textbook one: Fig. 6 forward on the full 6 x 121 inputs, Eq. 7 target, MSE,
  // torch::optim::Adam.
  for (TargetType type : { TargetType::DOUBLE_DQN, TargetType::DQN })
  {
    AgentConfig config;
    config.target = type;
    DdqnAgent agent(config, 3);
    const NetworkShape shape = agent.shape();
    QNetwork online(shape), target(shape);
    copyParameters(agent.online(), *online);
    copyParameters(agent.target(), *target);
    torch::optim::Adam adam(online->parameters(), torch::optim::AdamOptions(config.learning_rate)
                                                      .betas(std::make_tuple(config.adam_beta1, config.adam_beta2))
                                                      .eps(config.adam_epsilon));
    std::vector<Transition> batch;
    for (int i = 0; i < 24; ++i)  // repeated states and next states, all flag kinds
      batch.push_back(transition((i * 7) % 13 * 9, i % 3, static_cast<float>(i % 5) - 2.5f, (i * 5) % 11 * 11,
                                 i % 4 == 0 ? kTerminated : (i % 4 == 1 ? kTruncated : 0)));
    torch::Tensor x = torch::empty({ 24, 1, kStateRows, kStateBins });
    torch::Tensor xn = torch::empty({ 24, 1, kStateRows, kStateBins });
    torch::Tensor a = torch::empty({ 24, 1 }, torch::kLong);
    torch::Tensor r = torch::empty({ 24 });
    torch::Tensor d = torch::empty({ 24 });
    for (int i = 0; i < 24; ++i)
    {
      x[i].copy_(input(batch[i].state[0])[0]);
      xn[i].copy_(input(batch[i].next_state[0])[0]);
      a[i][0] = batch[i].action;
      r[i] = batch[i].reward;
      d[i] = batch[i].terminated() ? 1.0f : 0.0f;
    }
    for (int step = 0; step < 4; ++step)
    {
      const double loss = agent.trainOn(batch);
      torch::Tensor y;
      {
        torch::NoGradGuard no_grad;
        const torch::Tensor qn_target = target->forward(xn);
        torch::Tensor next_value;
        if (type == TargetType::DOUBLE_DQN)
          next_value = qn_target.gather(1, online->forward(xn).argmax(1, true)).squeeze(1);
        else
          next_value = std::get<0>(qn_target.max(1));
        y = r + config.gamma * (1 - d) * next_value;
      }
      const torch::Tensor reference_loss = torch::mse_loss(online->forward(x).gather(1, a).squeeze(1), y);
      adam.zero_grad();
      reference_loss.backward();
      adam.step();
      EXPECT_NEAR(loss, reference_loss.item<double>(), 1e-4 * std::abs(loss) + 1e-6) << "step " << step;
    }
    auto mine = agent.online().named_parameters();
    for (const auto& item : online->named_parameters())
      EXPECT_TRUE(torch::allclose(*mine.find(item.key()), item.value(), 1e-4, 2e-6)) << item.key();
  }
}

/// The network of Fig. 6 from plain torch modules (Conv2d, Linear), with the weights of `net`.
struct PlainFig6
{
  explicit PlainFig6(QNetworkImpl& net)
    : conv(torch::nn::Conv2dOptions(1, net.shape().conv_channels, net.shape().kernel_size).stride(net.shape().stride))
    , fc1(net.shape().flattenSize(), net.shape().hidden_units)
    , fc2(net.shape().hidden_units, net.shape().actions)
  {
    torch::NoGradGuard no_grad;
    conv->weight.copy_(net.conv->weight);
    conv->bias.copy_(net.conv->bias);
    fc1->weight.copy_(net.fc1->weight);
    fc1->bias.copy_(net.fc1->bias);
    fc2->weight.copy_(net.fc2->weight);
    fc2->bias.copy_(net.fc2->bias);
  }
  torch::Tensor forward(const torch::Tensor& x)
  {
    return fc2->forward(torch::relu(fc1->forward(torch::relu(conv->forward(x)).flatten(1))));
  }
  std::vector<torch::Tensor> parameters() const
  {
    return { conv->weight, conv->bias, fc1->weight, fc1->bias, fc2->weight, fc2->bias };
  }
  torch::nn::Conv2d conv;
  torch::nn::Linear fc1, fc2;
};

/// The input [1, 1, 6, 121] of an observation with one bin per row: row r is V^(codes[r]) (Eq. 11).
torch::Tensor rowsInput(const Observation& o)
{
  torch::Tensor x = torch::zeros({ 1, 1, kStateRows, kStateBins });
  for (int r = 0; r < kStateRows; ++r)
    x[0][0][r].copy_(input(o[r])[0][0][0]);
  return x;
}

TEST_F(DdqnAgentTest, GeneralPathMatchesAPlainConv2dNetwork)
{
  // Observations whose rows differ (one bin per row): the agent encodes them and runs the Fig. 6 forward;
  // the reference is torch::nn::Conv2d + Linear with the same weights, a textbook Double-DQN target, MSE
  // and torch::optim::Adam.
  const auto encoder = std::make_shared<BinRowsEncoder>(kStateRows);
  AgentConfig config;
  DdqnAgent agent(config, 3, encoder);
  EXPECT_FALSE(agent.rowReplicated());
  EXPECT_EQ(agent.shape().rows, 6);
  EXPECT_EQ(agent.shape().bins, 121);
  // Make the target net differ from the online net, so that Eq. 7 is observable.
  std::vector<Transition> warm;
  for (int i = 0; i < 6; ++i)
  {
    Transition t;
    t.state = Observation{ 10 * i, 20, 30 + i, 40, 120 - i, 0 };
    t.action = static_cast<std::int8_t>(i % 3);
    t.reward = static_cast<float>(i) - 2.0f;
    t.next_state = Observation{ 60, 10 * i, 5, 100, i, 118 };
    warm.push_back(t);
  }
  for (int i = 0; i < 5; ++i)
    agent.trainOn(warm);

  PlainFig6 online(agent.online()), target(agent.target());
  const std::vector<Observation> observations = { Observation{ 0, 30, 60, 90, 120, 1 },
                                                  Observation{ 60, 60, 60, 60, 60, 60 },
                                                  Observation{ 120, 119, 2, 2, 2, 57 } };
  for (const Observation& o : observations)
  {
    std::vector<float> q;
    agent.qValues(o, q);
    torch::NoGradGuard no_grad;
    const torch::Tensor reference = online.forward(rowsInput(o));
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(q[a], reference[0][a].item<float>(), 1e-5) << "action " << a;
    EXPECT_EQ(agent.greedyAction(o), reference.argmax(1).item<int64_t>());
  }
  EXPECT_THROW(agent.greedyAction(Observation(5)), std::out_of_range);                 // one code, not six
  EXPECT_THROW(agent.greedyAction(Observation{ 0, 0, 0, 0, 0, 121 }), std::out_of_range);  // a code > 120

  // One Double-DQN update on hand-made transitions, every flag kind.
  std::vector<Transition> batch;
  for (int i = 0; i < 8; ++i)
  {
    Transition t;
    t.state = Observation{ (13 * i) % 121, 60, (7 * i) % 121, 120 - i, 3 * i, 0 };
    t.action = static_cast<std::int8_t>(i % 3);
    t.reward = 0.5f * static_cast<float>(i) - 1.0f;
    t.next_state = Observation{ 60 + i, (29 * i) % 121, 0, 90, 45 - i, 2 * i };
    t.flags = i % 3 == 0 ? kTerminated : (i % 3 == 1 ? kTruncated : 0);
    batch.push_back(t);
  }
  torch::Tensor x = torch::empty({ 8, 1, kStateRows, kStateBins }), xn = torch::empty_like(x);
  torch::Tensor a = torch::empty({ 8, 1 }, torch::kLong), r = torch::empty({ 8 }), d = torch::empty({ 8 });
  for (int i = 0; i < 8; ++i)
  {
    x[i].copy_(rowsInput(batch[i].state)[0]);
    xn[i].copy_(rowsInput(batch[i].next_state)[0]);
    a[i][0] = batch[i].action;
    r[i] = batch[i].reward;
    d[i] = batch[i].terminated() ? 1.0f : 0.0f;
  }
  torch::Tensor y;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor best = online.forward(xn).argmax(1, true);
    y = r + config.gamma * (1 - d) * target.forward(xn).gather(1, best).squeeze(1);
  }
  const torch::Tensor agent_y = agent.targets(batch);
  EXPECT_TRUE(torch::allclose(agent_y, y, 1e-5, 1e-5));
  // One step from a fresh agent against a fresh torch::optim::Adam (the agent above holds Adam moments).
  torch::manual_seed(5);
  DdqnAgent fresh(config, 3, encoder);
  PlainFig6 fresh_online(fresh.online()), fresh_target(fresh.target());
  torch::optim::Adam adam(fresh_online.parameters(), torch::optim::AdamOptions(config.learning_rate)
                                                         .betas(std::make_tuple(config.adam_beta1, config.adam_beta2))
                                                         .eps(config.adam_epsilon));
  const double loss = fresh.trainOn(batch);
  torch::Tensor fresh_y;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor best = fresh_online.forward(xn).argmax(1, true);
    fresh_y = r + config.gamma * (1 - d) * fresh_target.forward(xn).gather(1, best).squeeze(1);
  }
  const torch::Tensor reference_loss = torch::mse_loss(fresh_online.forward(x).gather(1, a).squeeze(1), fresh_y);
  adam.zero_grad();
  reference_loss.backward();
  adam.step();
  EXPECT_NEAR(loss, reference_loss.item<double>(), 1e-4 * std::abs(loss) + 1e-6);
  const std::vector<torch::Tensor> mine = { fresh.online().conv->weight, fresh.online().conv->bias,
                                            fresh.online().fc1->weight,  fresh.online().fc1->bias,
                                            fresh.online().fc2->weight,  fresh.online().fc2->bias };
  const std::vector<torch::Tensor> theirs = fresh_online.parameters();
  for (std::size_t i = 0; i < mine.size(); ++i)
    EXPECT_TRUE(torch::allclose(mine[i], theirs[i], 1e-4, 2e-6)) << "parameter " << i;
  EXPECT_FALSE(torch::equal(fresh.online().fc1->weight, fresh.target().fc1->weight)) << "the update moved fc1";
}

TEST_F(DdqnAgentTest, GeneralPathOnEqualRowsIsTheFastPath)
{
  // With every row's code equal, the general path's input is the paper's: the same Q-values and the same
  // update as the fast path (row-replicated forward, cached target table), up to float rounding.
  torch::manual_seed(9);
  DdqnAgent fast(AgentConfig(), 3);
  torch::manual_seed(9);
  DdqnAgent general(AgentConfig(), 3, std::make_shared<BinRowsEncoder>(kStateRows));
  EXPECT_TRUE(fast.rowReplicated());
  std::vector<Transition> fast_batch, general_batch;
  for (int i = 0; i < 16; ++i)
  {
    fast_batch.push_back(transition((i * 17) % 121, i % 3, static_cast<float>(i % 4) - 1.5f, (i * 23) % 121,
                                    i % 5 == 0 ? kTerminated : 0));
    Transition t = fast_batch.back();
    t.state = Observation(std::vector<ObservationCode>(kStateRows, t.state[0]));
    t.next_state = Observation(std::vector<ObservationCode>(kStateRows, t.next_state[0]));
    general_batch.push_back(t);
  }
  for (int step = 0; step < 3; ++step)
    EXPECT_NEAR(fast.trainOn(fast_batch), general.trainOn(general_batch), 1e-4) << "step " << step;
  std::vector<float> qf, qg;
  for (int bin = 0; bin < kStateBins; bin += 12)
  {
    fast.qValues(Observation(bin), qf);
    general.qValues(Observation(std::vector<ObservationCode>(kStateRows, static_cast<ObservationCode>(bin))), qg);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(qf[a], qg[a], 1e-4) << "bin " << bin;
  }
}

TEST_F(DdqnAgentTest, GradientStepsReduceTheLoss)
{
  AgentConfig config;
  config.gamma = 0.0;  // fixed targets: plain regression
  DdqnAgent agent(config, 3);
  std::vector<Transition> batch;
  for (int s = 0; s < 121; s += 4)
    batch.push_back(transition(s, s % 3, static_cast<float>(s) / 10.0f - 6.0f, s, 0));
  const double first = agent.trainOn(batch);
  double last = first;
  for (int i = 0; i < 300; ++i)
    last = agent.trainOn(batch);
  EXPECT_LT(last, 0.1 * first);
}

TEST_F(DdqnAgentTest, HuberLossAndGradientClipping)
{
  const std::vector<Transition> batch = { transition(5, 0, 100.0f, 6, kTerminated),
                                          transition(50, 1, -100.0f, 51, kTerminated) };
  AgentConfig mse_config;
  AgentConfig huber_config;
  huber_config.loss = LossType::HUBER;
  torch::manual_seed(3);
  DdqnAgent mse(mse_config, 3);
  torch::manual_seed(3);
  DdqnAgent huber(huber_config, 3);
  const double mse_loss = mse.trainOn(batch);
  const double huber_loss = huber.trainOn(batch);
  EXPECT_GT(mse_loss, 5000.0);  // ~ 100^2
  EXPECT_LT(huber_loss, 150.0);  // ~ |100| - 0.5
  EXPECT_GT(huber_loss, 90.0);

  AgentConfig clipped_config;
  clipped_config.grad_clip_norm = 0.01;
  torch::manual_seed(3);
  DdqnAgent clipped(clipped_config, 3);
  clipped.trainOn(batch);
  EXPECT_LE(gradNorm(clipped.online()), 0.01 * (1 + 1e-4));
  EXPECT_GT(gradNorm(mse.online()), 1.0);  // unclipped
}

}  // namespace
}  // namespace snake_ddqn
