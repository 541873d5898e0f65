// The functions of a system's generated <system>_jacobian.hpp for the
// agreement tests (generated_agreement.hpp): every entry of every output,
// in jacobian_table order, at Params{}.
#pragma once

#include "codegen/jacobian_table.hpp"
#include "generated_agreement.hpp"

#define JACOBIAN_CPP_IMPLS(N)                                                                 \
  std::map<std::string, agreement::Impl> {                                                    \
    {"plant", [](const agreement::Point& x) {                                                 \
       const auto j = N::jacobian::plant(                                                     \
           agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot),                    \
           agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta), N::Params{});  \
       agreement::Outputs o;                                                                  \
       agreement::append(o, j.r_q);                                                           \
       agreement::append(o, j.r_q_dot);                                                       \
       agreement::append(o, j.G_q);                                                           \
       return o;                                                                              \
     }},                                                                                      \
    {"standard", [](const agreement::Point& x) {                                              \
       const auto j = N::jacobian::standard(agreement::vec<N::VecN>(x.q),                     \
                                            agreement::vec<N::VecN>(x.q_dot), N::Params{});   \
       agreement::Outputs o;                                                                  \
       agreement::append(o, j.u_q);                                                           \
       agreement::append(o, j.u_q_dot);                                                       \
       return o;                                                                              \
     }},                                                                                      \
    {"adaptive_paper", [](const agreement::Point& x) {                                        \
       return jacobian_agreement::outputs(N::jacobian::adaptive_paper(                        \
           agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot),                    \
           agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta_hat),            \
           N::Params{}));                                                                     \
     }},                                                                                      \
    {"adaptive_matched", [](const agreement::Point& x) {                                      \
       return jacobian_agreement::outputs(N::jacobian::adaptive_matched(                      \
           agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot),                    \
           agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta_hat),            \
           N::Params{}));                                                                     \
     }},                                                                                      \
  }

namespace jacobian_agreement {

/// An AdaptiveJacobian's outputs in table order.
template <class J>
agreement::Outputs outputs(const J& j) {
  agreement::Outputs o;
  agreement::append(o, j.u_q);
  agreement::append(o, j.u_q_dot);
  agreement::append(o, j.u_beta_hat);
  agreement::append(o, j.b_q);
  agreement::append(o, j.b_q_dot);
  agreement::append(o, j.b_beta_hat);
  return o;
}

}  // namespace jacobian_agreement
