/* wqueue.h - the write queue every store backend puts in front of its writer thread: posted
 * operations wait in FIFO order (a post blocks while pending_max are queued), the writer takes
 * them in groups of at most batch_max (one transaction each) and completes a group, calling
 * each operation's done callback with the group's outcome. The mutex also guards the
 * backend's own counters and flags (its struct embeds the queue). */
#ifndef WTD_WQUEUE_H
#define WTD_WQUEUE_H

#include <pthread.h>

#include "store.h"

typedef struct wtd_wqueue {
    pthread_mutex_t mu;
    pthread_cond_t have_work, room;
    wtd_op *head, *tail;
    int batch_max, pending_max;
    int pending;       /* posted and not yet completed */
    int stopping;      /* set by wtd_wqueue_stop: take returns NULL once the queue is empty */
    int writable;      /* 1 while the last group committed */
    long commits, ops; /* groups completed and operations carried */
} wtd_wqueue;

void wtd_wqueue_init(wtd_wqueue *q, int batch_max, int pending_max);
void wtd_wqueue_destroy(wtd_wqueue *q);
/* Queues op (its err cleared), waiting while pending_max are queued and not stopping. */
void wtd_wqueue_post(wtd_wqueue *q, wtd_op *op);
/* The writer: waits for and takes the next group (linked by next, NULL-terminated); NULL
 * once stopping with nothing queued. */
wtd_op *wtd_wqueue_take(wtd_wqueue *q);
/* The writer: completes a group taken, failure NULL when it committed (each operation keeps
 * its own outcome) or the cause every operation fails with. */
void wtd_wqueue_complete(wtd_wqueue *q, wtd_op *group, const wtd_err *failure);
/* Wakes the writer to finish (and a post waiting for room). */
void wtd_wqueue_stop(wtd_wqueue *q);

#endif
