#include "engine/dpm/dpm_torch_net.h"

namespace slip {
namespace {

Eigen::MatrixXf ToEigen(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  const int64_t rows = c.size(0), cols = c.dim() == 2 ? c.size(1) : 1;
  // torch is row-major
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m(c.data_ptr<float>(), rows, cols);
  return m;
}

torch::Tensor ToTorch(const Eigen::MatrixXf& m) {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  return torch::from_blob(r.data(), {r.rows(), r.cols()}, torch::kFloat32).clone();
}

torch::Tensor ToTorch(const Eigen::VectorXf& v) {
  return torch::from_blob(const_cast<float*>(v.data()), {v.size()}, torch::kFloat32).clone();
}

}  // namespace

DpmNetImpl::DpmNetImpl(const DpmArchitecture& a, int features) : arch_(a) {
  lstm = register_module(
      "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(features, a.lstm_hidden).num_layers(a.lstm_layers).batch_first(true)));
  dense1 = register_module("dense1", torch::nn::Linear(kDpmWindow * a.lstm_hidden, a.dense1));
  dense2 = register_module("dense2", torch::nn::Linear(a.dense1, a.dense2));
  dense3 = register_module("dense3", torch::nn::Linear(a.dense2, kDpmHorizon));
  dropout = register_module("dropout", torch::nn::Dropout(torch::nn::DropoutOptions(a.dropout)));
}

torch::Tensor DpmNetImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = std::get<0>(lstm->forward(x));  // [B, T, H]
  h = h.flatten(1);                                 // [B, T * H], frame-major
  h = dropout->forward(torch::relu(dense1->forward(h)));
  h = dropout->forward(torch::relu(dense2->forward(h)));
  return dense3->forward(h);
}

void ExportDpmWeights(DpmNet& net, DpmModel& model) {
  torch::NoGradGuard no_grad;
  model.lstm.clear();
  for (int l = 0; l < net->architecture().lstm_layers; ++l) {
    const std::string s = std::to_string(l);
    auto p = net->lstm->named_parameters();
    DpmLstmWeights w;
    w.w_ih = ToEigen(p["weight_ih_l" + s]);
    w.w_hh = ToEigen(p["weight_hh_l" + s]);
    w.b = ToEigen(p["bias_ih_l" + s] + p["bias_hh_l" + s]);
    model.lstm.push_back(std::move(w));
  }
  torch::nn::Linear* dense[3] = {&net->dense1, &net->dense2, &net->dense3};
  for (int k = 0; k < 3; ++k) {
    model.dense[k].w = ToEigen((*dense[k])->weight);
    model.dense[k].b = ToEigen((*dense[k])->bias);
  }
}

DpmNet MakeDpmNet(const DpmModel& model) {
  DpmNet net(model.architecture, model.features());
  torch::NoGradGuard no_grad;
  auto p = net->lstm->named_parameters();
  for (int l = 0; l < model.architecture.lstm_layers; ++l) {
    const std::string s = std::to_string(l);
    p["weight_ih_l" + s].copy_(ToTorch(model.lstm[l].w_ih));
    p["weight_hh_l" + s].copy_(ToTorch(model.lstm[l].w_hh));
    p["bias_ih_l" + s].copy_(ToTorch(Eigen::VectorXf(model.lstm[l].b)));
    p["bias_hh_l" + s].zero_();
  }
  torch::nn::Linear* dense[3] = {&net->dense1, &net->dense2, &net->dense3};
  for (int k = 0; k < 3; ++k) {
    (*dense[k])->weight.copy_(ToTorch(model.dense[k].w));
    (*dense[k])->bias.copy_(ToTorch(Eigen::VectorXf(model.dense[k].b)));
  }
  return net;
}

}  // namespace slip
