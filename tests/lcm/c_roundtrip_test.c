/* The C bindings (the firmware side is C): an nsnt_state_t with a
 * variable-length array and an nsnt_run_status_t published and received back
 * through a real lcm_t on memq://. Built with -Wall -Wextra -Wpedantic -Werror,
 * as are the generated sources. Exit status 0 on success, 1 with a message. */
#include <lcm/lcm.h>
#include <nsnt_run_status_t.h>
#include <nsnt_state_t.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

enum {
    kTrailers = 3
};

typedef struct {
    int states;
    int statuses;
    int failures;
} inbox_t;

/* Counts a failed check and says which. */
static void check(inbox_t *inbox, int ok, const char *what) {
    if (!ok) {
        fprintf(stderr, "c_roundtrip_test: FAILED: %s\n", what);
        inbox->failures++;
    }
}

/* Returns 1 when a and b agree to the last bit that matters for a round trip. */
static int same(double a, double b) {
    return fabs(a - b) <= 1e-15 * (1.0 + fabs(a));
}

/* Checks a received state_t against what main() sent. */
static void on_state(const lcm_recv_buf_t *rbuf, const char *channel, const nsnt_state_t *msg, void *user) {
    inbox_t *inbox = (inbox_t *)user;
    int i;
    (void)rbuf;
    inbox->states++;
    check(inbox, strcmp(channel, "NSNT_STATE") == 0, "state channel name");
    check(inbox, msg->utime == 1230000 && msg->period == 123, "state utime and period");
    check(inbox, same(msg->t_s, 1.23) && same(msg->theta_N_rad, -2.25), "state t and heading");
    check(inbox, msg->n_trailers == kTrailers && msg->n_segments == kTrailers + 1, "state array lengths");
    if (msg->n_trailers == kTrailers && msg->n_segments == kTrailers + 1) {
        for (i = 0; i < kTrailers; i++) {
            check(inbox, same(msg->beta_rad[i], 0.25 * (i + 1)), "state beta");
        }
        for (i = 0; i <= kTrailers; i++) {
            check(inbox,
                  same(msg->segment_x_m[i], 1.0 + i) && same(msg->segment_y_m[i], -1.0 - i) &&
                      same(msg->segment_theta_rad[i], 0.5 * i),
                  "state segment poses");
        }
    }
    check(inbox, msg->jackknife == 1, "state jackknife");
}

/* Checks a received run_status_t against what main() sent. */
static void on_status(const lcm_recv_buf_t *rbuf, const char *channel, const nsnt_run_status_t *msg, void *user) {
    inbox_t *inbox = (inbox_t *)user;
    (void)rbuf;
    (void)channel;
    inbox->statuses++;
    check(inbox, msg->mode == NSNT_RUN_STATUS_T_MODE_REALISTIC, "status mode constant");
    check(inbox, msg->faults == 0x8004 && msg->status == 3, "status faults and code");
    check(inbox, same(msg->stop_factor, 0.5) && same(msg->e_pos_m, 0.001), "status doubles");
}

int main(void) {
    double beta[kTrailers] = {0.25, 0.5, 0.75};
    double seg_theta[kTrailers + 1] = {0.0, 0.5, 1.0, 1.5};
    double seg_x[kTrailers + 1] = {1.0, 2.0, 3.0, 4.0};
    double seg_y[kTrailers + 1] = {-1.0, -2.0, -3.0, -4.0};
    nsnt_state_t state;
    nsnt_run_status_t status;
    inbox_t inbox = {0, 0, 0};
    lcm_t *lcm = lcm_create("memq://");
    int i;
    if (lcm == NULL) {
        fprintf(stderr, "c_roundtrip_test: FAILED: lcm_create(memq://)\n");
        return 1;
    }
    memset(&state, 0, sizeof state);
    state.utime = 1230000;
    state.period = 123;
    state.t_s = 1.23;
    state.theta_N_rad = -2.25;
    state.n_trailers = kTrailers;
    state.beta_rad = beta;
    state.n_segments = kTrailers + 1;
    state.segment_theta_rad = seg_theta;
    state.segment_x_m = seg_x;
    state.segment_y_m = seg_y;
    state.jackknife = 1;
    memset(&status, 0, sizeof status);
    status.mode = NSNT_RUN_STATUS_T_MODE_REALISTIC;
    status.status = 3;
    status.faults = 0x8004;
    status.stop_factor = 0.5;
    status.e_pos_m = 0.001;

    nsnt_state_t_subscription_t *state_sub = nsnt_state_t_subscribe(lcm, "NSNT_STATE", on_state, &inbox);
    nsnt_run_status_t_subscription_t *status_sub = nsnt_run_status_t_subscribe(lcm, "NSNT_STATUS", on_status, &inbox);
    check(&inbox, state_sub != NULL && status_sub != NULL, "subscribe");
    check(&inbox, nsnt_state_t_publish(lcm, "NSNT_STATE", &state) == 0, "publish state");
    check(&inbox, nsnt_run_status_t_publish(lcm, "NSNT_STATUS", &status) == 0, "publish status");
    /* memq delivers in this process; the timeout only guards against a hang. */
    for (i = 0; i < 2; i++) {
        check(&inbox, lcm_handle_timeout(lcm, 1000) > 0, "a message was handled");
    }
    check(&inbox, inbox.states == 1 && inbox.statuses == 1, "one message of each type");
    /* lcm_destroy() does not free the typed subscriptions: each is released here. */
    if (state_sub != NULL) {
        check(&inbox, nsnt_state_t_unsubscribe(lcm, state_sub) == 0, "unsubscribe state");
    }
    if (status_sub != NULL) {
        check(&inbox, nsnt_run_status_t_unsubscribe(lcm, status_sub) == 0, "unsubscribe status");
    }
    lcm_destroy(lcm);
    if (inbox.failures == 0) {
        printf("c_roundtrip_test: state_t and run_status_t survived memq:// intact\n");
    }
    return inbox.failures == 0 ? 0 : 1;
}
