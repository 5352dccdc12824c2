/* studies.h - studies in wtd (DESIGN.md "Studies"): POST/GET/DELETE /v1/studies[/ID], the member
 * table (/table.csv) and the analysis (/analysis), and the expander that turns each live study
 * into member jobs on the normal queue, lazily (a member is submitted only while the queue has
 * room, so a million-member study never sits in memory or in the queue at once).
 *
 * Durability: the study row is written before the 201; each member's job is inserted with its
 * (study, member) in one transaction, one job a member (a unique index), so after a crash the
 * expander resumes with the members not yet submitted and the queue with the jobs not yet
 * done: every member runs to completion once. On a shared store each node loads the live
 * studies at its start, and one node at a time expands a study: the one holding its lease
 * (store op study_claim, renewed while it expands); another node takes a study over once the
 * lease has run out, after reading back the members already submitted. A member's result row keeps its responses only,
 * unless the study asks for whole results ("keep_results": true).
 */
#ifndef WTD_STUDIES_H
#define WTD_STUDIES_H

#include <stdint.h>

#include "engine.h"
#include "jobs.h"
#include "rc.h"
#include "store.h"

typedef struct wtd_studies wtd_studies;
struct wtd_resp;

wtd_rc wtd_studies_create(wtd_store *store, const wtd_engine *eng, wtd_studies **out, wtd_err *e);
/* The jobs' finish hook (wtd_jobs_config.finish_hook, user: the wtd_studies). */
char *wtd_studies_finish_hook(void *user, int64_t job_id, char *result);
/* Loads the live studies of the store and starts the expander. queue_max: the queue's size
 * (the expander keeps at most half of it for study members); renew_s: how often the expander
 * renews the lease on the studies it expands (the store's heartbeat, shorter than its lease). */
wtd_rc wtd_studies_start(wtd_studies *st, wtd_jobs *jobs, int queue_max, double renew_s, wtd_err *e);
/* Stops the expander (members not submitted stay for the next start). NULL is fine. */
void wtd_studies_stop(wtd_studies *st);
void wtd_studies_free(wtd_studies *st);

/* A request under /v1/studies: method (routes.h wtd_method), path, body, the Idempotency-Key
 * of a POST (NULL: none; routes.c checks its length and that no request with it is in
 * progress); fills resp. */
void wtd_studies_route(wtd_studies *st, int method, const char *path, const char *body, size_t body_len, const char *idem_key,
                       struct wtd_resp *resp);

#endif
