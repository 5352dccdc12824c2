/* study_impl.h - the parsed study shared by the files of solver/study/ (internal).
 *
 * study_parse.c fills it from the document; study_design.c draws member inputs from it;
 * study_member.c builds member cases and reads responses; study_table.c keeps the member table;
 * study_analysis.c and the estimator files (study_stats.c, study_v50.c, study_sobol.c) read it.
 */
#ifndef WT_STUDY_IMPL_H
#define WT_STUDY_IMPL_H

#include <jansson.h>
#include <stddef.h>

#include <wt/study.h>

#define WT_STUDY_MAX_VARS 64
#define WT_STUDY_MAX_RESPONSES 64
#define WT_STUDY_MAX_ANALYSES 64
/* gsl_qrng_sobol handles up to 40 dimensions; Saltelli's design uses two per input. */
#define WT_SOBOL_MAX_DIM 40

typedef enum wt_design_kind { WT_DESIGN_GRID, WT_DESIGN_RANDOM, WT_DESIGN_LHS, WT_DESIGN_SOBOL, WT_DESIGN_SALTELLI } wt_design_kind;

typedef enum wt_var_kind {
    WT_VAR_VALUES,       /* listed values (a range with a count is expanded to values) */
    WT_VAR_DISTRIBUTION, /* drawn through its inverse CDF from a design uniform */
    WT_VAR_CALIBRATION,  /* alpha, beta, gamma from the fit's covariance: three inputs */
} wt_var_kind;

typedef enum wt_dist_kind {
    WT_DIST_UNIFORM, WT_DIST_NORMAL, WT_DIST_TRUNCNORMAL, WT_DIST_LOGNORMAL, WT_DIST_TRIANGULAR, WT_DIST_DISCRETE
} wt_dist_kind;

typedef struct wt_dist {
    wt_dist_kind kind;
    double a, b, c, d; /* SI: uniform low, high; normal mean, sd; truncated mean, sd, low, high;
                          lognormal mu, sigma of the log; triangular low, mode, high */
    double *values, *cum; /* discrete: values and cumulative weights (n_values) */
    size_t n_values;
} wt_dist;

typedef struct wt_study_var {
    wt_var_kind kind;
    char path[WT_PATH_MAX]; /* JSON pointer into the case */
    double *values;         /* WT_VAR_VALUES: SI */
    size_t n_values;
    wt_dist dist;
    /* WT_VAR_CALIBRATION: mean, Cholesky factor of the covariance (lower), the reference. */
    double cal_mean[3], cal_chol[3][3];
    json_t *cal_reference; /* the /retardation/reference object of the members (owned) */
    int from_range;        /* values expanded from "range" (errors name that field) */
    size_t first_input;    /* index of its first input column */
    size_t n_dims;         /* design uniforms it takes: 0 (values in turn), 1, or 3 */
    size_t first_dim;
    wt_dim dim;            /* dimension of its values: members get them as "X <SI unit>" strings */
} wt_study_var;

/* Reductions of an array response; count is the number of elements (layers entered, ...). */
typedef enum wt_reduce { WT_REDUCE_NONE, WT_REDUCE_MAX, WT_REDUCE_MIN, WT_REDUCE_MEAN, WT_REDUCE_LAST, WT_REDUCE_COUNT } wt_reduce;

typedef struct wt_study_response {
    char path[WT_PATH_MAX];
    char name[WT_PATH_MAX]; /* column name: the path, with ":max" etc. for a reduction */
    wt_reduce reduce;
} wt_study_response;

typedef enum wt_analysis_kind { WT_AN_STATISTICS, WT_AN_PROBABILITY, WT_AN_V50, WT_AN_SOBOL, WT_AN_CORRELATION } wt_analysis_kind;

typedef struct wt_analysis_spec {
    wt_analysis_kind kind;
    long response;   /* response index, -1: all (statistics, correlation) */
    long input;      /* v50: input column of the velocity */
    /* probability and v50: the event is text in `texts` (equals / perforated), or num above
     * (or below) threshold */
    char texts[8][WT_STUDY_TEXT_MAX];
    size_t n_texts;
    int has_threshold, below;
    double threshold;
    int clopper_pearson; /* probability interval: 0 Wilson, 1 Clopper-Pearson */
    int logit;           /* v50 link: 0 probit, 1 logit */
    long bootstrap;      /* sobol resamples */
    long bins;           /* statistics histogram bins */
    double quantiles[16];
    size_t n_quantiles;
} wt_analysis_spec;

struct wt_study {
    json_t *doc;  /* the document as given */
    json_t *base; /* the base case document (borrowed from doc) */
    json_t *base_resolved; /* the base case resolved (SI, defaults filled; owned) */
    wt_design_kind design;
    unsigned long seed;
    size_t samples; /* random, lhs, sobol: members; saltelli: base samples N */
    size_t size;    /* members */
    wt_study_var vars[WT_STUDY_MAX_VARS];
    size_t n_vars;
    size_t n_inputs;
    char input_names[WT_STUDY_MAX_VARS + 2][WT_PATH_MAX];
    size_t n_dims; /* design uniforms per member (saltelli: per matrix) */
    wt_study_response responses[WT_STUDY_MAX_RESPONSES];
    size_t n_responses;
    wt_analysis_spec analyses[WT_STUDY_MAX_ANALYSES];
    size_t n_analyses;
    int keep_results;
    int scramble; /* sobol, saltelli: 1 random digital shift from the seed (default), 0 none */
};

/* study_design.c: the design uniforms of member i (n_dims of them, in (0,1)), the Saltelli
 * position of the member (block = base sample, k: 0 = A, 1 = B, 2 + j = A with column j of B). */
void wt__study_saltelli_position(const wt_study *s, size_t i, size_t *block, size_t *k);
/* Inverse CDF of a distribution at u in (0, 1). */
double wt__dist_quantile(const wt_dist *d, double u);
/* Mixes a 64-bit key (splitmix64 finaliser): seeds member generators and permutations. */
unsigned long long wt__study_mix(unsigned long long x);

/* study_member.c: sets the value at JSON pointer path in doc, creating the last member (and
 * missing objects on the way). WT_EINVAL with a reason when the path cannot be applied. */
wt_status wt__json_pointer_set(json_t *doc, const char *path, json_t *value, char *why, size_t whylen);
/* The value at path (borrowed), NULL when there is none. */
json_t *wt__json_pointer_get(json_t *doc, const char *path);
/* Writes variable var's value(s) x (SI; three for the calibration) into the case document. */
wt_status wt__study_apply_var(const wt_study_var *var, const double *x, json_t *doc, char *why, size_t whylen);
/* The case value of x (SI) of dimension dim: a number when dimensionless, else "X <SI unit>"
 * (a case refuses an angle without its unit). New reference. */
json_t *wt__study_value_json(double x, wt_dim dim);

/* study_table.c: column access for the estimators. */
struct wt_study_table {
    const wt_study *s;
    size_t n;
    unsigned char *status;
    double *x; /* n * n_inputs */
    double *y; /* n * n_responses: numbers, or the code of a text (texts[k][code]) */
    char (*texts)[16][WT_STUDY_TEXT_MAX]; /* per response: distinct texts seen */
    unsigned char *n_texts;               /* per response */
    unsigned char *is_text;               /* per response: 1 text, 0 number, 2 unknown yet */
};
/* The text of member i's response k, or NULL when it is not a text. */
const char *wt__study_table_text(const wt_study_table *t, size_t i, size_t k);

/* Estimators (study_stats.c, study_v50.c, study_sobol.c): each returns a new JSON object with
 * the analysis's numbers, or one with an "error" saying why not. */
json_t *wt__study_statistics(const wt_study_table *t, const wt_analysis_spec *a);
json_t *wt__study_probability(const wt_study_table *t, const wt_analysis_spec *a);
json_t *wt__study_correlation(const wt_study_table *t, const wt_analysis_spec *a);
json_t *wt__study_v50(const wt_study_table *t, const wt_analysis_spec *a);
json_t *wt__study_sobol(const wt_study_table *t, const wt_analysis_spec *a);
/* study_analysis.c: a number, or null when not finite (a new reference). */
json_t *wt__study_json_number(double x);
/* study_analysis.c: {"code", "message"} for an analysis not computed. */
json_t *wt__study_refusal(const char *code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Whether member i's response k is an event of a (probability, v50): 1, 0, or -1 unknown. */
int wt__study_event(const wt_study_table *t, const wt_analysis_spec *a, size_t i, size_t k);

/* study_stats.c: the 95 % interval of a binomial proportion x/n (Wilson, or Clopper-Pearson). */
void wt__binomial_interval(long x, size_t n, int clopper_pearson, double ci[2]);

/* V50 fit on (v, y) pairs (exposed for the validation programs). */
typedef struct wt_v50_fit {
    double v50, sigma;        /* m/s */
    double v50_se, sigma_se;  /* Fisher-information standard errors */
    double ci_fisher[2], ci_lr[2], sigma_ci[2];
    double loglik;
    int iterations;
} wt_v50_fit;
wt_status wt__v50_mle(const double *v, const int *y, size_t n, int logit, wt_v50_fit *out, char *why, size_t whylen);

/* Sobol' indices from the Saltelli blocks of one response: f has n_blocks * (d + 2) values. */
typedef struct wt_sobol_index {
    double first, total, first_ci[2], total_ci[2];
} wt_sobol_index;
wt_status wt__sobol_indices(const double *f, size_t n_blocks, size_t d, long bootstrap, unsigned long seed,
                           wt_sobol_index *out);

#endif
