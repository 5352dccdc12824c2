/* studies_impl.h - what studies.c (the expander and the finish hook) and studies_http.c (the
 * HTTP resources) share (internal). */
#ifndef WTD_STUDIES_IMPL_H
#define WTD_STUDIES_IMPL_H

#include <pthread.h>
#include <stdint.h>

#include "studies.h"
#include <wt/study.h>

/* A study being expanded (or whose members are still running). */
typedef struct active {
    int64_t id;
    wt_study *s;
    wt_study_cursor *cur; /* the next member to submit */
    size_t next;          /* its index */
    unsigned char *have;  /* after a restart with holes: members already submitted (else NULL) */
    int dismissed;
    int inflight;         /* submissions posted, not yet committed */
    int held;             /* this node holds the study's expansion lease */
    int need_sync;        /* the members submitted must be read back from the store before expanding */
    int64_t claim_at_ms;  /* when to claim (or renew) the lease next */
    struct active *link;
} active;

typedef struct member_ref {
    int64_t job_id; /* 0: free slot */
    active *a;
    size_t member;
} member_ref;

struct wtd_studies {
    wtd_store *store;
    const wtd_engine *eng;
    wtd_jobs *jobs;
    int room;              /* queue places the expander may fill */
    int64_t renew_ms;      /* the expansion lease is renewed this often */
    pthread_mutex_t analysis_mu; /* one analysis at a time (each holds its study's table) */
    pthread_mutex_t mu;    /* everything below */
    pthread_cond_t wake;
    active *list;
    member_ref *map;       /* open addressing on job id: the members submitted and not finished */
    size_t map_cap, map_n;
    int inflight;
    int stopping, started;
    pthread_t thread;
};

/* The live study id (loaded when needed: NULL when unknown or dismissed). Lock held. */
active *wtd_studies_find(wtd_studies *st, int64_t id);
/* Adds a study just stored (its document parsed as s, owned from here on) and wakes the
 * expander; an id already known frees s. */
void wtd_studies_add(wtd_studies *st, int64_t id, wt_study *s);
/* Stops expanding study id and cancels its members not done. */
void wtd_studies_dismiss(wtd_studies *st, int64_t id);

#endif
