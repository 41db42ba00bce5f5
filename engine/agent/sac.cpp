#include "agent/sac.h"

#include <cmath>
#include <cstring>

#include "env/search_observation.h"

namespace seeker {

namespace {
using L = SearchObservationLayout;
constexpr int kConvOut = 32 * 7 * 7;  // 15 -> 15 (pad 1) -> 7 (stride 2)
constexpr int kEncoded = 128;

void copyParams(torch::nn::Module& to, const torch::nn::Module& from) {
    torch::NoGradGuard ng;
    auto a = to.parameters(), b = from.parameters();
    for (size_t i = 0; i < a.size(); ++i) a[i].copy_(b[i]);
}

void softUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
    torch::NoGradGuard ng;
    auto a = target.parameters(), b = source.parameters();
    for (size_t i = 0; i < a.size(); ++i) a[i].mul_(1.0 - tau).add_(b[i], tau);
}
}  // namespace

EncoderImpl::EncoderImpl() {
    conv1 = register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(L::kCropChannels, 16, 3).padding(1)));
    conv2 = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 32, 3).stride(2)));
    fc = register_module("fc", torch::nn::Linear(kConvOut, kEncoded));
}

int EncoderImpl::features() { return kEncoded + L::kCoarseSize + L::kVectorSize; }

torch::Tensor EncoderImpl::forward(const torch::Tensor& obs) {
    const int64_t B = obs.size(0);
    auto img = obs.narrow(1, 0, L::kImageSize).reshape({B, L::kCropChannels, L::kCrop, L::kCrop});
    auto x = torch::relu(conv2(torch::relu(conv1(img))));
    x = torch::relu(fc(x.reshape({B, kConvOut})));
    return torch::cat({x, obs.narrow(1, L::kImageSize, L::kCoarseSize + L::kVectorSize)}, 1);
}

SacActorImpl::SacActorImpl(int hidden) {
    enc = register_module("enc", Encoder());
    l1 = register_module("l1", torch::nn::Linear(EncoderImpl::features(), hidden));
    l2 = register_module("l2", torch::nn::Linear(hidden, hidden));
    out = register_module("out", torch::nn::Linear(hidden, 4));
}

std::pair<torch::Tensor, torch::Tensor> SacActorImpl::forward(const torch::Tensor& obs) {
    auto h = torch::relu(l2(torch::relu(l1(enc(obs)))));
    auto o = out(h);
    return {o.narrow(1, 0, 2), o.narrow(1, 2, 2).clamp(-5.0, 2.0)};
}

SacCriticImpl::SacCriticImpl(int hidden) {
    enc = register_module("enc", Encoder());
    l1 = register_module("l1", torch::nn::Linear(EncoderImpl::features() + 2, hidden));
    l2 = register_module("l2", torch::nn::Linear(hidden, hidden));
    out = register_module("out", torch::nn::Linear(hidden, 1));
}

torch::Tensor SacCriticImpl::forward(const torch::Tensor& obs, const torch::Tensor& act) {
    auto h = torch::relu(l1(torch::cat({enc(obs), act}, 1)));
    return out(torch::relu(l2(h)));
}

SacAgent::SacAgent(const SacConfig& c)
    : cfg_(c), actor_(c.hidden), q1_(c.hidden), q2_(c.hidden), q1t_(c.hidden), q2t_(c.hidden) {
    copyParams(*q1t_, *q1_);
    copyParams(*q2t_, *q2_);
    logAlpha_ = torch::full({1}, std::log(c.initialAlpha), torch::requires_grad());
    actorOpt_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(c.actorLr));
    std::vector<torch::Tensor> qs = q1_->parameters();
    for (auto& p : q2_->parameters()) qs.push_back(p);
    criticOpt_ = std::make_unique<torch::optim::Adam>(qs, torch::optim::AdamOptions(c.criticLr));
    alphaOpt_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{logAlpha_}, torch::optim::AdamOptions(c.alphaLr));
    in1_ = torch::empty({1, L::kSize});
}

std::pair<torch::Tensor, torch::Tensor> SacAgent::sample(SacActor& net, const torch::Tensor& obs) {
    auto [mean, logStd] = net->forward(obs);
    auto std = logStd.exp();
    auto x = mean + std * torch::randn_like(mean);
    auto u = torch::tanh(x);
    // log N(x; mean, std) - sum log(1 - tanh(x)^2), the latter in its stable form.
    auto logp = (-0.5 * ((x - mean) / std).pow(2) - logStd - 0.5 * std::log(2 * M_PI)).sum(1, true);
    logp = logp - (2.0 * (std::log(2.0) - x - torch::softplus(-2.0 * x))).sum(1, true);
    return {u, logp};
}

std::array<float, 2> SacAgent::act(const float* obs, bool deterministic) {
    torch::NoGradGuard ng;
    std::memcpy(in1_.data_ptr<float>(), obs, sizeof(float) * L::kSize);
    torch::Tensor u;
    if (deterministic) u = torch::tanh(actor_->forward(in1_).first);
    else u = sample(actor_, in1_).first;
    const float* p = u.data_ptr<float>();
    return {p[0], p[1]};
}

SacLosses SacAgent::update(const torch::Tensor& obs, const torch::Tensor& act, const torch::Tensor& rew, const torch::Tensor& next,
                           const torch::Tensor& notDone) {
    SacLosses out;
    const auto alpha = logAlpha_.exp().detach();
    torch::Tensor y;
    {
        torch::NoGradGuard ng;
        auto [a2, logp2] = sample(actor_, next);
        auto q = torch::min(q1t_->forward(next, a2), q2t_->forward(next, a2)) - alpha * logp2;
        y = rew + cfg_.gamma * notDone * q;
    }
    auto criticLoss = torch::mse_loss(q1_->forward(obs, act), y) + torch::mse_loss(q2_->forward(obs, act), y);
    criticOpt_->zero_grad();
    criticLoss.backward();
    criticOpt_->step();
    out.critic = criticLoss.item<double>();

    auto [a, logp] = sample(actor_, obs);
    auto qa = torch::min(q1_->forward(obs, a), q2_->forward(obs, a));
    auto actorLoss = (alpha * logp - qa).mean();
    actorOpt_->zero_grad();
    actorLoss.backward();
    actorOpt_->step();
    out.actor = actorLoss.item<double>();
    out.entropy = -logp.mean().item<double>();

    auto alphaLoss = -(logAlpha_ * (logp.detach() + cfg_.targetEntropy)).mean();
    alphaOpt_->zero_grad();
    alphaLoss.backward();
    alphaOpt_->step();
    out.alpha = logAlpha_.exp().item<double>();

    softUpdate(*q1t_, *q1_, cfg_.tau);
    softUpdate(*q2t_, *q2_, cfg_.tau);
    ++updates_;
    return out;
}

void SacAgent::saveActor(SacActor& actor, torch::serialize::OutputArchive& a) {
    torch::serialize::OutputArchive sub;
    actor->save(sub);
    a.write("actor", sub);
}

void SacAgent::loadActor(SacActor& actor, torch::serialize::InputArchive& a) {
    torch::serialize::InputArchive sub;
    a.read("actor", sub);
    actor->load(sub);
}

void SacAgent::save(torch::serialize::OutputArchive& a) {
    saveActor(actor_, a);
    const std::pair<const char*, torch::nn::Module*> nets[] = {{"q1", q1_.get()}, {"q2", q2_.get()}, {"q1t", q1t_.get()}, {"q2t", q2t_.get()}};
    for (const auto& [name, m] : nets) {
        torch::serialize::OutputArchive sub;
        m->save(sub);
        a.write(name, sub);
    }
    const std::pair<const char*, torch::optim::Optimizer*> opts[] = {{"actor_opt", actorOpt_.get()}, {"critic_opt", criticOpt_.get()}, {"alpha_opt", alphaOpt_.get()}};
    for (const auto& [name, o] : opts) {
        torch::serialize::OutputArchive sub;
        o->save(sub);
        a.write(name, sub);
    }
    a.write("log_alpha", logAlpha_.detach());
    a.write("updates", torch::tensor(updates_));
}

void SacAgent::load(torch::serialize::InputArchive& a) {
    loadActor(actor_, a);
    const std::pair<const char*, torch::nn::Module*> nets[] = {{"q1", q1_.get()}, {"q2", q2_.get()}, {"q1t", q1t_.get()}, {"q2t", q2t_.get()}};
    for (const auto& [name, m] : nets) {
        torch::serialize::InputArchive sub;
        a.read(name, sub);
        m->load(sub);
    }
    const std::pair<const char*, torch::optim::Optimizer*> opts[] = {{"actor_opt", actorOpt_.get()}, {"critic_opt", criticOpt_.get()}, {"alpha_opt", alphaOpt_.get()}};
    for (const auto& [name, o] : opts) {
        torch::serialize::InputArchive sub;
        a.read(name, sub);
        o->load(sub);
    }
    torch::Tensor la, up;
    a.read("log_alpha", la);
    a.read("updates", up);
    {
        torch::NoGradGuard ng;
        logAlpha_.copy_(la);
    }
    updates_ = up.item<int64_t>();
}

}  // namespace seeker
