/* The contract between generated code and the idapbc runtime.
 *
 * Every generated system exposes one `idapbc_system` table: sizes, names,
 * scenarios and plain function pointers on double arrays. The runtime only
 * ever talks to a system through this table, whether the code was compiled
 * into the runtime (shipped systems in generated/) or compiled on the fly into
 * a shared object and loaded with dlopen (a user's new spec).
 *
 * Conventions: vectors are contiguous doubles; matrices are column-major.
 * The flat parameter vector `prm` is [parameters..., gains..., gamma_1..k],
 * where the gains block holds the controller gains, then the spec's design
 * constants (both the controller's, tunable with --set; n_gains counts both).
 * Pure C so that the table is ABI-stable across compilers.
 */
#ifndef IDAPBC_SYSTEM_ABI_H
#define IDAPBC_SYSTEM_ABI_H

#define IDAPBC_ABI_VERSION 2
#define IDAPBC_ENTRY_SYMBOL "idapbc_system_entry"

#ifdef __cplusplus
extern "C" {
#endif

enum { IDAPBC_LAW_PAPER = 0, IDAPBC_LAW_MATCHED = 1 };

typedef struct idapbc_named {
  const char* name;  /* identifier, e.g. "q1" */
  const char* label; /* for people, e.g. "ball position" */
  const char* unit;  /* e.g. "m"; "rad" angles are plotted in degrees */
} idapbc_named;

typedef struct idapbc_scenario {
  const char* name;
  const char* title;
  double t_end;
  const double* q0;        /* n */
  const double* q_dot0;    /* n */
  const double* beta_hat0; /* k */
  const double* beta_true; /* k */
  const double* prm;       /* n_prm: the scenario's full parameter vector */
  int n_claims;
  const char* const* claims; /* the paper's claims, for comparison tables */
} idapbc_scenario;

typedef struct idapbc_system {
  int abi_version;
  const char* name;
  const char* title;
  const char* spec_hash;
  const char* generator_version;
  int n, m, k, n_prm;
  int n_parameters, n_gains; /* prm = [n_parameters, n_gains, k gamma]; n_gains: gains
                              * and design constants */
  const idapbc_named* coordinates; /* n */
  const idapbc_named* inputs;      /* m */
  const idapbc_named* uncertain;   /* k */
  const idapbc_named* prm_info;    /* n_prm */
  const double* prm_default;       /* n_prm */
  const double* domain_lo;         /* n */
  const double* domain_hi;         /* n */
  const double* q_star;            /* n, at the default parameters */
  int needs_acceleration;          /* u* or beta_hat_dot depends on q_ddot */
  int default_law;
  int n_scenarios;
  const idapbc_scenario* scenarios;

  /* p = M(q) q_dot (nominal M) */
  void (*momentum)(const double* q, const double* q_dot, const double* prm, double* p);
  /* standard IDA-PBC: u_es (m) and u_di (m) */
  void (*standard)(const double* q, const double* p, const double* prm, double* u_es, double* u_di);
  /* adaptive IDA-PBC, affine in q_ddot: u* = u0 + U1 q_ddot (U1: m x n),
   * beta_hat_dot = b0 + B1 q_ddot (B1: k x n) */
  void (*adaptive)(int law, const double* q, const double* q_dot, const double* p,
                   const double* beta_hat, const double* prm, double* u0, double* U1,
                   double* b0, double* B1);
  /* H_d, y_d (m), grad_q H_d (n) and M_d^-1 p (n) */
  void (*energy)(const double* q, const double* p, const double* prm, double* H_d,
                 double* y_d, double* grad_q_Hd, double* Md_inv_p);
  /* predicted d/dt H_d* of the adaptive loop (docs/mathematics.md §8) */
  double (*dHd_star_dt)(int law, const double* q, const double* q_dot, const double* q_ddot,
                        const double* p, const double* beta_hat, const double* beta,
                        const double* prm);
  /* predicted d/dt H_d of the standard loop on the true plant:
   * -y_d^T Kv y_d - (M_d^-1 p)^T Phi^T beta */
  double (*dHd_dt)(const double* q, const double* q_dot, const double* q_ddot,
                   const double* p, const double* beta, const double* prm);
  /* true plant: (M + A(beta)) q_ddot = G u + f(q, q_dot; beta).
   * mass: n x n, f: n, G: n x m */
  void (*plant)(const double* q, const double* q_dot, const double* beta, const double* prm,
                double* mass, double* f, double* G);
  /* p_dot = d/dt (M(q) q_dot) = M q_ddot + M_dot q_dot */
  void (*momentum_rate)(const double* q, const double* q_dot, const double* q_ddot,
                        const double* prm, double* p_dot);

  /* Partial derivatives for stiff integrators (docs/mathematics.md §13), all
   * at a fixed q_ddot, with p = M(q) q_dot where a controller uses p. A null
   * pointer: the runtime differentiates the right-hand side numerically.
   * Plant, residual r = G u + f - (M + A) q_ddot: r_q = dr/dq and
   * r_q_dot = dr/dq_dot without the G u term (n x n each), and
   * G_q = [dG/dq_1 ... dG/dq_n] (n x m n). */
  void (*plant_jacobian)(const double* q, const double* q_dot, const double* q_ddot,
                         const double* beta, const double* prm, double* r_q, double* r_q_dot,
                         double* G_q);
  /* standard: du/dq and du/dq_dot (m x n each) */
  void (*standard_jacobian)(const double* q, const double* q_dot, const double* prm,
                            double* u_q, double* u_q_dot);
  /* adaptive: u* by q, q_dot (m x n), beta_hat (m x k); beta_hat_dot by q,
   * q_dot (k x n), beta_hat (k x k) */
  void (*adaptive_jacobian)(int law, const double* q, const double* q_dot, const double* q_ddot,
                            const double* beta_hat, const double* prm, double* u_q,
                            double* u_q_dot, double* u_beta_hat, double* b_q, double* b_q_dot,
                            double* b_beta_hat);
} idapbc_system;

typedef const idapbc_system* (*idapbc_system_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* IDAPBC_SYSTEM_ABI_H */
