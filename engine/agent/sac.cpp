#include "agent/sac.h"

#include <cmath>
#include <cstring>

#include "env/search_observation.h"

namespace seeker {

namespace {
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

EncoderImpl::EncoderImpl(int observation) {
    const SearchObservationShape& s = searchObservationShape(observation);
    this->observation = s.version;
    channels = s.channels, cells = s.cells, image = s.imageSize, rest = s.restSize;
    const int out = (cells - 3) / 2 + 1;  // 15 -> 15 (pad 1) -> 7 (stride 2); 11 -> 5
    convOut = 32 * out * out;
    conv1 = register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, 16, 3).padding(1)));
    conv2 = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(16, 32, 3).stride(2)));
    fc = register_module("fc", torch::nn::Linear(convOut, kEncoded));
}

int EncoderImpl::features() const { return kEncoded + rest; }
int EncoderImpl::inputs() const { return image + rest; }

torch::Tensor EncoderImpl::forward(const torch::Tensor& obs) {
    const int64_t B = obs.size(0);
    auto img = obs.narrow(1, 0, image).reshape({B, channels, cells, cells});
    auto x = torch::relu(conv2(torch::relu(conv1(img))));
    x = torch::relu(fc(x.reshape({B, convOut})));
    return torch::cat({x, obs.narrow(1, image, rest)}, 1);
}

SacActorImpl::SacActorImpl(int hidden, int observation) {
    enc = register_module("enc", Encoder(observation));
    l1 = register_module("l1", torch::nn::Linear(enc->features(), hidden));
    l2 = register_module("l2", torch::nn::Linear(hidden, hidden));
    out = register_module("out", torch::nn::Linear(hidden, 4));
}

std::pair<torch::Tensor, torch::Tensor> SacActorImpl::forward(const torch::Tensor& obs) {
    auto h = torch::relu(l2(torch::relu(l1(enc(obs)))));
    auto o = out(h);
    return {o.narrow(1, 0, 2), o.narrow(1, 2, 2).clamp(-5.0, 2.0)};
}

SacCriticImpl::SacCriticImpl(int hidden, int observation) {
    enc = register_module("enc", Encoder(observation));
    l1 = register_module("l1", torch::nn::Linear(enc->features() + 2, hidden));
    l2 = register_module("l2", torch::nn::Linear(hidden, hidden));
    out = register_module("out", torch::nn::Linear(hidden, 1));
}

torch::Tensor SacCriticImpl::forward(const torch::Tensor& obs, const torch::Tensor& act) {
    auto h = torch::relu(l1(torch::cat({enc(obs), act}, 1)));
    return out(torch::relu(l2(h)));
}

SacAgent::SacAgent(const SacConfig& c, int observation)
    : cfg_(c),
      actor_(c.hidden, observation),
      q1_(c.hidden, observation),
      q2_(c.hidden, observation),
      q1t_(c.hidden, observation),
      q2t_(c.hidden, observation) {
    copyParams(*q1t_, *q1_);
    copyParams(*q2t_, *q2_);
    logAlpha_ = torch::full({1}, std::log(c.initialAlpha), torch::requires_grad());
    actorOpt_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(c.actorLr));
    std::vector<torch::Tensor> qs = q1_->parameters();
    for (auto& p : q2_->parameters()) qs.push_back(p);
    criticOpt_ = std::make_unique<torch::optim::Adam>(qs, torch::optim::AdamOptions(c.criticLr));
    alphaOpt_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{logAlpha_}, torch::optim::AdamOptions(c.alphaLr));
    in1_ = torch::empty({1, actor_->enc->inputs()});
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
    std::memcpy(in1_.data_ptr<float>(), obs, sizeof(float) * size_t(actor_->enc->inputs()));
    torch::Tensor u;
    if (deterministic)
        u = torch::tanh(actor_->forward(in1_).first);
    else
        u = sample(actor_, in1_).first;
    const float* p = u.data_ptr<float>();
    return {p[0], p[1]};
}

SacLosses SacAgent::update(const torch::Tensor& obs, const torch::Tensor& act, const torch::Tensor& rew, const torch::Tensor& next,
                           const torch::Tensor& notDone, const torch::Tensor& demoObs, const torch::Tensor& demoAct, double bcWeight, double rlWeight,
                           bool tuneTemperature) {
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
    const bool imitates = demoObs.defined() && bcWeight > 0;
    auto objective = alpha * logp - qa;
    // Beside imitation, SAC's term is taken over the batch's mean |Q| (TD3+BC's normalization),
    // so its weight compares with the imitation's whatever the rewards' scale: raw, the critics'
    // values (the generalist's reward, up to +2 a step and +1 a visit, summed over about 33 steps
    // at gamma 0.97) outweighed a cloning loss near 0.04 and pulled the actor off its labels.
    if (imitates && rlWeight > 0) objective = objective / qa.abs().mean().detach().clamp_min(1e-6);
    auto actorLoss = rlWeight * objective.mean();
    if (imitates) {
        auto cloning = torch::mse_loss(torch::tanh(actor_->forward(demoObs).first), demoAct);
        out.cloning = cloning.item<double>();
        actorLoss = actorLoss + bcWeight * cloning;
    }
    // Nothing to learn (no SAC weight, no labels): no step, which Adam's moments would still move.
    if (rlWeight > 0 || imitates) {
        actorOpt_->zero_grad();
        actorLoss.backward();
        actorOpt_->step();
    }
    out.actor = actorLoss.item<double>();
    out.entropy = -logp.mean().item<double>();

    if (tuneTemperature) {
        auto alphaLoss = -(logAlpha_ * (logp.detach() + cfg_.targetEntropy)).mean();
        alphaOpt_->zero_grad();
        alphaLoss.backward();
        alphaOpt_->step();
    }
    out.alpha = logAlpha_.exp().item<double>();

    softUpdate(*q1t_, *q1_, cfg_.tau);
    softUpdate(*q2t_, *q2_, cfg_.tau);
    ++updates_;
    return out;
}

double SacAgent::imitate(const torch::Tensor& demoObs, const torch::Tensor& demoAct) {
    auto loss = torch::mse_loss(torch::tanh(actor_->forward(demoObs).first), demoAct);
    actorOpt_->zero_grad();
    loss.backward();
    actorOpt_->step();
    ++updates_;
    return loss.item<double>();
}

void SacAgent::writeModule(BlobFileWriter& w, const std::string& prefix, torch::nn::Module& m) {
    for (const auto& p : m.named_parameters()) {
        const torch::Tensor t = p.value().detach().contiguous();
        w.addF32(prefix + "/" + p.key(), t.data_ptr<float>(), size_t(t.numel()));
    }
}

bool SacAgent::readModule(const BlobFile& f, const std::string& prefix, torch::nn::Module& m, std::string& why) {
    torch::NoGradGuard ng;
    for (auto& p : m.named_parameters()) {
        std::string_view bytes;
        if (!f.get(prefix + "/" + p.key(), BlobType::F32, size_t(p.value().numel()), bytes, why)) return false;
        std::memcpy(p.value().data_ptr<float>(), bytes.data(), bytes.size());
    }
    return true;
}

namespace {

// Adam's per-parameter state (its step count and both moments), by the parameter's position.
void writeAdam(BlobFileWriter& w, const std::string& prefix, torch::optim::Adam& opt, nlohmann::json& steps) {
    auto& params = opt.param_groups()[0].params();
    nlohmann::json s = nlohmann::json::array();
    for (size_t k = 0; k < params.size(); ++k) {
        auto it = opt.state().find(c10::guts::to_string(params[k].unsafeGetTensorImpl()));
        if (it == opt.state().end()) {
            s.push_back(0);
            continue;
        }
        auto& st = static_cast<torch::optim::AdamParamState&>(*it->second);
        s.push_back(st.step());
        const torch::Tensor a = st.exp_avg().contiguous(), b = st.exp_avg_sq().contiguous();
        w.addF32(prefix + "/" + std::to_string(k) + "/m", a.data_ptr<float>(), size_t(a.numel()));
        w.addF32(prefix + "/" + std::to_string(k) + "/v", b.data_ptr<float>(), size_t(b.numel()));
    }
    steps[prefix] = s;
}

bool readAdam(const BlobFile& f, const std::string& prefix, torch::optim::Adam& opt, const nlohmann::json& steps, std::string& why) {
    auto& params = opt.param_groups()[0].params();
    const auto it = steps.find(prefix);
    if (it == steps.end() || !it->is_array() || it->size() != params.size()) return why = "the optimiser state " + prefix + " is missing", false;
    for (size_t k = 0; k < params.size(); ++k) {
        if (!(*it)[k].is_number_integer() || (*it)[k].get<int64_t>() < 0) return why = "the optimiser state " + prefix + " is damaged", false;
        const int64_t step = (*it)[k].get<int64_t>();
        if (step == 0) continue;
        std::string_view m, v;
        const size_t n = size_t(params[k].numel());
        if (!f.get(prefix + "/" + std::to_string(k) + "/m", BlobType::F32, n, m, why) ||
            !f.get(prefix + "/" + std::to_string(k) + "/v", BlobType::F32, n, v, why))
            return false;
        auto st = std::make_unique<torch::optim::AdamParamState>();
        st->step(step);
        st->exp_avg(torch::empty_like(params[k]));
        st->exp_avg_sq(torch::empty_like(params[k]));
        std::memcpy(st->exp_avg().data_ptr<float>(), m.data(), m.size());
        std::memcpy(st->exp_avg_sq().data_ptr<float>(), v.data(), v.size());
        opt.state()[c10::guts::to_string(params[k].unsafeGetTensorImpl())] = std::move(st);
    }
    return true;
}

}  // namespace

void SacAgent::writeBlobs(BlobFileWriter& w, int64_t& updates, nlohmann::json& adamSteps) {
    writeModule(w, "actor", *actor_);
    writeModule(w, "q1", *q1_);
    writeModule(w, "q2", *q2_);
    writeModule(w, "q1t", *q1t_);
    writeModule(w, "q2t", *q2t_);
    writeAdam(w, "actor_opt", *actorOpt_, adamSteps);
    writeAdam(w, "critic_opt", *criticOpt_, adamSteps);
    writeAdam(w, "alpha_opt", *alphaOpt_, adamSteps);
    const torch::Tensor la = logAlpha_.detach().contiguous();
    w.addF32("log_alpha", la.data_ptr<float>(), 1);
    updates = updates_;
}

bool SacAgent::readBlobs(const BlobFile& f, int64_t updates, const nlohmann::json& adamSteps, std::string& why) {
    if (!readModule(f, "actor", *actor_, why) || !readModule(f, "q1", *q1_, why) || !readModule(f, "q2", *q2_, why) ||
        !readModule(f, "q1t", *q1t_, why) || !readModule(f, "q2t", *q2t_, why) || !readAdam(f, "actor_opt", *actorOpt_, adamSteps, why) ||
        !readAdam(f, "critic_opt", *criticOpt_, adamSteps, why) || !readAdam(f, "alpha_opt", *alphaOpt_, adamSteps, why))
        return false;
    std::string_view la;
    if (!f.get("log_alpha", BlobType::F32, 1, la, why)) return false;
    float v;
    std::memcpy(&v, la.data(), sizeof v);
    if (!std::isfinite(v)) return why = "the temperature is not a finite number", false;
    {
        torch::NoGradGuard ng;
        logAlpha_.fill_(v);
    }
    updates_ = updates;
    return true;
}

}  // namespace seeker
