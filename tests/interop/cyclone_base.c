/* One robot's base on Eclipse Cyclone DDS (issue 21 item 5; docs/robot-interface.md "Another
 * DDS"): what a ROS 2 robot driver on rmw_cyclonedds does. It reads geometry_msgs/Twist commands
 * on rt/<ns>/cmd_vel (reliable, volatile, keep last 10), integrates them as a holonomic base
 * (the command is in the base frame), and publishes nav_msgs/Odometry on rt/<ns>/odom at 50 Hz
 * (header frame "odom", child "base_link"). A command older than 0.5 s stops the base, as
 * drivers do. The types come from idl/ros2 through Cyclone's idlc, so the type names and the
 * wire layout are the ones Fast DDS's side was generated from.
 *
 * Usage: corca-cyclone-base --ns NS [--domain D] [--seconds S]
 * Exits 0 after S seconds (default 30) or on SIGINT/SIGTERM, 2 on bad usage, 4 when DDS fails.
 * Peers and interfaces come from CYCLONEDDS_URI (loopback here has no multicast). */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"

static volatile sig_atomic_t stop_requested = 0;

static void on_signal(int sig) {
  (void)sig;
  stop_requested = 1;
}

static double wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double steady_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Letters, digits, '_' and single '/' between tokens: enough of ROS 2's rules for a test. */
static int valid_namespace(const char* ns) {
  size_t n = strlen(ns);
  if (n == 0 || ns[0] == '/' || ns[n - 1] == '/') return 0;
  for (size_t i = 0; i < n; ++i) {
    char c = ns[i];
    int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '_' || (c == '/' && ns[i + 1] != '/');
    if (!ok) return 0;
  }
  return 1;
}

static void set_stamp(builtin_interfaces_msg_dds__Time_* stamp, double t) {
  double whole = floor(t);
  stamp->sec = (int32_t)whole;
  stamp->nanosec = (uint32_t)((t - whole) * 1e9);
  if (stamp->nanosec > 999999999u) stamp->nanosec = 999999999u;
}

static int usage(const char* why) {
  fprintf(stderr, "corca-cyclone-base: %s (usage: --ns NS [--domain D] [--seconds S])\n", why);
  return 2;
}

int main(int argc, char** argv) {
  const char* ns = NULL;
  long domain = 0;
  double seconds = 30.0;
  for (int i = 1; i < argc; ++i) {
    if (i + 1 >= argc) return usage("every option takes a value");
    char* end = NULL;
    if (strcmp(argv[i], "--ns") == 0) {
      ns = argv[++i];
      if (ns[0] == '/') ++ns;
    } else if (strcmp(argv[i], "--domain") == 0) {
      domain = strtol(argv[++i], &end, 10);
      if (*end != '\0' || domain < 0 || domain > 232) return usage("--domain must be 0 to 232");
    } else if (strcmp(argv[i], "--seconds") == 0) {
      seconds = strtod(argv[++i], &end);
      if (*end != '\0' || !(seconds > 0.0)) return usage("--seconds must be positive");
    } else {
      return usage("unknown option");
    }
  }
  if (!ns) return usage("--ns is required");
  if (!valid_namespace(ns)) {
    fprintf(stderr, "corca-cyclone-base: namespace '%s' is not a ROS 2 namespace\n", ns);
    return 2;
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  char command_topic[300];
  char odom_topic[300];
  snprintf(command_topic, sizeof command_topic, "rt/%s/cmd_vel", ns);
  snprintf(odom_topic, sizeof odom_topic, "rt/%s/odom", ns);

  dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "corca-cyclone-base: cannot create a participant: %s\n",
            dds_strretcode(-participant));
    return 4;
  }
  dds_entity_t cmd_topic =
      dds_create_topic(participant, &geometry_msgs_msg_dds__Twist__desc, command_topic, NULL, NULL);
  dds_entity_t pose_topic =
      dds_create_topic(participant, &nav_msgs_msg_dds__Odometry__desc, odom_topic, NULL, NULL);
  /* ROS 2's default QoS on both: reliable, volatile, keep last 10. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  dds_entity_t reader = dds_create_reader(participant, cmd_topic, qos, NULL);
  dds_entity_t writer = dds_create_writer(participant, pose_topic, qos, NULL);
  dds_delete_qos(qos);
  if (cmd_topic < 0 || pose_topic < 0 || reader < 0 || writer < 0) {
    fprintf(stderr, "corca-cyclone-base: cannot create the endpoints on %s and %s\n", command_topic,
            odom_topic);
    dds_delete(participant);
    return 4;
  }
  printf("corca-cyclone-base: %s -> %s on domain %ld\n", command_topic, odom_topic, domain);
  fflush(stdout);

  double x = 0.0, y = 0.0, yaw = 0.0;
  double vx = 0.0, vy = 0.0, omega = 0.0;
  double last_command = -1e9;
  long commands = 0;
  const double start = steady_seconds();
  double previous = start;
  while (!stop_requested && steady_seconds() - start < seconds) {
    geometry_msgs_msg_dds__Twist_ twist;
    void* samples[1] = {&twist};
    dds_sample_info_t info[1];
    while (dds_take(reader, samples, info, 1, 1) > 0) {
      if (!info[0].valid_data) continue;
      vx = twist.linear.x;
      vy = twist.linear.y;
      omega = twist.angular.z;
      last_command = steady_seconds();
      ++commands;
    }
    const double now = steady_seconds();
    if (now - last_command > 0.5) vx = vy = omega = 0.0;
    const double dt = now - previous;
    previous = now;
    /* The command is in the base frame: turn it into the odometry frame at the current yaw. */
    x += (cos(yaw) * vx - sin(yaw) * vy) * dt;
    y += (sin(yaw) * vx + cos(yaw) * vy) * dt;
    yaw = remainder(yaw + omega * dt, 2.0 * M_PI);

    nav_msgs_msg_dds__Odometry_ odom;
    memset(&odom, 0, sizeof odom);
    set_stamp(&odom.header.stamp, wall_seconds());
    odom.header.frame_id = (char*)"odom";
    odom.child_frame_id = (char*)"base_link";
    odom.pose.pose.position.x = x;
    odom.pose.pose.position.y = y;
    odom.pose.pose.orientation.z = sin(yaw / 2.0);
    odom.pose.pose.orientation.w = cos(yaw / 2.0);
    odom.twist.twist.linear.x = vx;
    odom.twist.twist.linear.y = vy;
    odom.twist.twist.angular.z = omega;
    dds_write(writer, &odom);
    dds_sleepfor(DDS_MSECS(20));
  }
  printf("corca-cyclone-base: %ld commands, ended at (%.3f, %.3f, %.3f)\n", commands, x, y, yaw);
  dds_delete(participant);
  return 0;
}
