#include "agent/ddpg.h"

#include <cmath>
#include <cstring>

namespace seeker {

DdpgAgent::DdpgAgent(int obsSize, const TrainConfig& cfg) : cfg_(cfg), obsSize_(obsSize) {
    const int L = cfg.hiddenLayers, U = cfg.hiddenUnits, A = kActionSize;
    actor_ = Mlp(obsSize, A, L, U, true);
    critic_ = Mlp(obsSize + A, 1, L, U, false);
    actorTarget_ = Mlp(obsSize, A, L, U, true);
    criticTarget_ = Mlp(obsSize + A, 1, L, U, false);
    actorTarget_.flat().copy_(actor_.flat());
    criticTarget_.flat().copy_(critic_.flat());
    actorOpt_ = FlatAdam(actor_.flat(), cfg.actorLr);
    criticOpt_ = FlatAdam(critic_.flat(), cfg.criticLr);
    gradActor_ = actor_.makeGrad();
    gradCritic_ = critic_.makeGrad();
    if (twin()) {
        critic2_ = Mlp(obsSize + A, 1, L, U, false);
        critic2Target_ = Mlp(obsSize + A, 1, L, U, false);
        critic2Target_.flat().copy_(critic2_.flat());
        critic2Opt_ = FlatAdam(critic2_.flat(), cfg.criticLr);
        gradCritic2_ = critic2_.makeGrad();
    }
    const int B = cfg.batchSize;
    bObs_ = torch::empty({B, obsSize});
    bAct_ = torch::empty({B, A});
    bRew_ = torch::empty({B, 1});
    bNext_ = torch::empty({B, obsSize});
    bNotDone_ = torch::empty({B, 1});
    criticIn_ = torch::empty({B, obsSize + A});
    nextIn_ = torch::empty({B, obsSize + A});
    y_ = torch::empty({B, 1});
    dQ_ = torch::empty({B, 1});
    act1In_ = torch::empty({1, obsSize});
}

std::array<float, 2> DdpgAgent::act(const float* obs) {
    torch::NoGradGuard ng;
    std::memcpy(act1In_.data_ptr<float>(), obs, sizeof(float) * size_t(obsSize_));
    const torch::Tensor& u = actor_.forward(act1In_, cAct1_);
    const float* p = u.data_ptr<float>();
    return {p[0], p[1]};
}

void DdpgAgent::softUpdate(torch::Tensor& target, const torch::Tensor& source, double tau) { target.mul_(1.0 - tau).add_(source, tau); }

UpdateLosses DdpgAgent::update(const ReplayBuffer& buffer, Rng& rng) {
    buffer.sampleIndices(rng, cfg_.batchSize, idx_);
    buffer.gather(idx_, bObs_.data_ptr<float>(), bAct_.data_ptr<float>(), bRew_.data_ptr<float>(), bNext_.data_ptr<float>(),
                  bNotDone_.data_ptr<float>());
    return updateOn(bObs_, bAct_, bRew_, bNext_, bNotDone_);
}

UpdateLosses DdpgAgent::updateOn(const torch::Tensor& obs, const torch::Tensor& act, const torch::Tensor& rew, const torch::Tensor& next,
                                 const torch::Tensor& notDone) {
    torch::NoGradGuard ng;
    UpdateLosses out;
    const int D = obsSize_, A = kActionSize;
    const double B = double(obs.size(0));
    const bool td3 = twin();

    // Target (eq. 7): y = r + gamma * Q'(s', pi'(s')), with no bootstrap past a terminal state.
    nextIn_.narrow(1, 0, D).copy_(next);
    torch::Tensor nextAct = nextIn_.narrow(1, D, A);
    nextAct.copy_(actorTarget_.forward(next, cActorT_));
    if (td3) {
        torch::Tensor noise = (torch::randn_like(nextAct) * cfg_.targetNoise).clamp_(-cfg_.noiseClip, cfg_.noiseClip);
        nextAct.add_(noise).clamp_(-1.0, 1.0);
    }
    const torch::Tensor& qNext = criticTarget_.forward(nextIn_, cCriticT_);
    if (td3)
        at::minimum_out(y_, qNext, critic2Target_.forward(nextIn_, cCritic2T_));
    else
        y_.copy_(qNext);
    y_.mul_(notDone).mul_(cfg_.gamma).add_(rew);

    // Critic: mean squared TD error.
    criticIn_.narrow(1, 0, D).copy_(obs);
    criticIn_.narrow(1, D, A).copy_(act);
    auto fitCritic = [&](Mlp& net, Mlp::Cache& cache, FlatAdam& opt, Mlp::Grad& grad) {
        const torch::Tensor& q = net.forward(criticIn_, cache);
        at::sub_out(dQ_, q, y_);
        const double loss = dQ_.square().mean().item<double>();
        dQ_.mul_(2.0 / B);
        net.backward(cache, dQ_, &grad);
        opt.step(net.flat(), grad.flat);
        return loss;
    };
    out.critic = fitCritic(critic_, cCritic_, criticOpt_, gradCritic_);
    if (td3) out.critic += fitCritic(critic2_, cCritic2_, critic2Opt_, gradCritic2_);

    ++updates_;
    if (td3 && updates_ % cfg_.policyDelay != 0) return out;

    // Actor (eq. 8): climb Q(s, pi(s)) through the updated critic, the critic held fixed.
    const torch::Tensor& a = actor_.forward(obs, cActor_);
    criticIn_.narrow(1, D, A).copy_(a);
    const torch::Tensor& q = critic_.forward(criticIn_, cCriticA_);
    out.actor = -q.mean().item<double>();
    dQ_.fill_(-1.0 / B);
    critic_.backward(cCriticA_, dQ_, nullptr, D, A);
    actor_.backward(cActor_, cCriticA_.inputGrad, &gradActor_);
    actorOpt_.step(actor_.flat(), gradActor_.flat);
    out.actorUpdated = true;

    softUpdate(actorTarget_.flat(), actor_.flat(), cfg_.tau);
    softUpdate(criticTarget_.flat(), critic_.flat(), cfg_.tau);
    if (td3) softUpdate(critic2Target_.flat(), critic2_.flat(), cfg_.tau);
    return out;
}

}  // namespace seeker
