/* wqueue.c - the write queue of the store backends (see wqueue.h): FIFO of posted operations,
 * groups for the writer thread, back-pressure on posts, and completion bookkeeping. */
#include "wqueue.h"

#include <stdio.h>

void wtd_wqueue_init(wtd_wqueue *q, int batch_max, int pending_max)
{
    q->head = q->tail = NULL;
    q->batch_max = batch_max > 0 ? batch_max : 1;
    q->pending_max = pending_max > 0 ? pending_max : 1;
    q->pending = q->stopping = 0;
    q->writable = 1;
    q->commits = q->ops = 0;
    pthread_mutex_init(&q->mu, NULL);
    pthread_cond_init(&q->have_work, NULL);
    pthread_cond_init(&q->room, NULL);
}

void wtd_wqueue_destroy(wtd_wqueue *q)
{
    pthread_mutex_destroy(&q->mu);
    pthread_cond_destroy(&q->have_work);
    pthread_cond_destroy(&q->room);
}

void wtd_wqueue_post(wtd_wqueue *q, wtd_op *op)
{
    op->next = NULL;
    wtd_err_clear(&op->err);
    pthread_mutex_lock(&q->mu);
    while (q->pending >= q->pending_max && !q->stopping) pthread_cond_wait(&q->room, &q->mu);
    if (q->tail) q->tail->next = op;
    else q->head = op;
    q->tail = op;
    q->pending++;
    pthread_cond_signal(&q->have_work);
    pthread_mutex_unlock(&q->mu);
}

wtd_op *wtd_wqueue_take(wtd_wqueue *q)
{
    pthread_mutex_lock(&q->mu);
    while (!q->head && !q->stopping) pthread_cond_wait(&q->have_work, &q->mu);
    wtd_op *group = q->head, *last = q->head;
    if (group) {
        int n = 1;
        while (last->next && n < q->batch_max) last = last->next, n++;
        q->head = last->next;
        if (!q->head) q->tail = NULL;
        last->next = NULL;
    }
    pthread_mutex_unlock(&q->mu);
    return group;
}

void wtd_wqueue_complete(wtd_wqueue *q, wtd_op *group, const wtd_err *failure)
{
    int n = 0;
    for (wtd_op *op = group; op; op = op->next) n++;
    pthread_mutex_lock(&q->mu);
    q->commits++;
    q->ops += n;
    pthread_mutex_unlock(&q->mu);
    while (group) {
        wtd_op *next = group->next;
        if (failure) group->err = *failure;
        else if (group->err.rc == WTD_FENCED) fprintf(stderr, "wtd: store: refused: %s\n", group->err.msg);
        wtd_op_done_fn done = group->done;
        if (done) done(group); /* may free it */
        group = next;
    }
    pthread_mutex_lock(&q->mu);
    q->pending -= n;
    q->writable = !failure;
    pthread_cond_broadcast(&q->room);
    pthread_mutex_unlock(&q->mu);
}

void wtd_wqueue_stop(wtd_wqueue *q)
{
    pthread_mutex_lock(&q->mu);
    q->stopping = 1;
    pthread_cond_broadcast(&q->have_work);
    pthread_cond_broadcast(&q->room);
    pthread_mutex_unlock(&q->mu);
}
