#!/usr/bin/env python3
"""An independent RTDE client, written from UR's protocol as UR's own Python client speaks it (standard
library only), run against slipsim's UR server by rtde_python_client_test.cpp.

Usage: rtde_python_client.py PORT. Exits 0 and prints "ok", or prints the problem and exits 1.
"""
import socket
import struct
import sys

TYPES = {
    "VECTOR6D": ">6d", "VECTOR3D": ">3d", "VECTOR6INT32": ">6i", "VECTOR6UINT32": ">6I", "DOUBLE": ">d",
    "UINT64": ">Q", "UINT32": ">I", "INT32": ">i", "BOOL": ">?", "UINT8": ">B",
}


class Rtde:
    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=3.0)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.buf = b""

    def send(self, cmd, payload=b""):
        self.sock.sendall(struct.pack(">HB", len(payload) + 3, ord(cmd)) + payload)

    def recv(self):
        while True:
            if len(self.buf) >= 3:
                size, cmd = struct.unpack_from(">HB", self.buf)
                if size < 3:
                    raise ValueError("package size below the header")
                if len(self.buf) >= size:
                    payload = self.buf[3:size]
                    self.buf = self.buf[size:]
                    return chr(cmd), payload
            chunk = self.sock.recv(4096)
            if not chunk:
                raise ConnectionError("the server closed the connection")
            self.buf += chunk

    def request(self, cmd, payload=b""):
        self.send(cmd, payload)
        while True:
            got, body = self.recv()
            if got == cmd:
                return body
            if got not in "MU":
                raise ValueError("unexpected package %r while waiting for %r" % (got, cmd))


def expect(condition, problem):
    if not condition:
        print(problem)
        sys.exit(1)


def types_of(reply, with_id=True):
    text = reply[1:] if with_id else reply
    return reply[0] if with_id else None, text.decode("ascii").split(",")


def main():
    port = int(sys.argv[1])
    r = Rtde(port)
    accepted = r.request("V", struct.pack(">H", 2))
    expect(len(accepted) == 1 and accepted[0] == 1, "protocol v2 not accepted: %r" % accepted)
    version = r.request("v")
    expect(len(version) == 16, "controller version of %d bytes" % len(version))
    major, minor, bugfix, build = struct.unpack(">IIII", version)
    expect(not (major == 3 and minor <= 2 and bugfix < 19171), "controller too old for UR's client")

    # UR's record example recipe (CB3 part) plus the bridge's fields
    names = ["timestamp", "target_q", "target_qd", "target_qdd", "target_current", "target_moment", "actual_q",
             "actual_qd", "actual_current", "joint_control_output", "actual_TCP_pose", "actual_TCP_speed",
             "actual_TCP_force", "target_TCP_pose", "target_TCP_speed", "actual_digital_input_bits",
             "joint_temperatures", "actual_execution_time", "robot_mode", "joint_mode", "safety_status",
             "actual_tool_accelerometer", "speed_scaling", "target_speed_fraction", "actual_momentum",
             "actual_main_voltage", "actual_robot_voltage", "actual_robot_current", "actual_joint_voltage",
             "actual_digital_output_bits", "runtime_state", "elbow_position", "elbow_velocity",
             "robot_status_bits", "safety_status_bits", "safety_mode", "output_bit_registers0_to_31",
             "output_bit_register_64", "input_int_register_30"]
    names += ["output_int_register_%d" % i for i in range(48)]
    names += ["output_double_register_%d" % i for i in range(48)]
    reply = r.request("O", struct.pack(">d", 125.0) + ",".join(names).encode("ascii"))
    out_id, out_types = types_of(reply)
    expect(len(out_types) == len(names), "%d types for %d names" % (len(out_types), len(names)))
    for name, t in zip(names, out_types):
        expect(t in TYPES, "output %s: type %r (UR's client accepts only the ten types)" % (name, t))
    expect(out_types[names.index("actual_q")] == "VECTOR6D", "actual_q is not VECTOR6D")
    expect(out_types[names.index("robot_mode")] == "INT32", "robot_mode is not INT32")
    expect(out_types[names.index("runtime_state")] == "UINT32", "runtime_state is not UINT32")

    bad = r.request("O", struct.pack(">d", 125.0) + b"timestamp,not_a_field")
    _, bad_types = types_of(bad)
    expect(bad_types == ["DOUBLE", "NOT_FOUND"], "unknown field answered %r" % bad_types)
    reply = r.request("O", struct.pack(">d", 125.0) + ",".join(names).encode("ascii"))
    out_id, out_types = types_of(reply)

    in_names = ["input_int_register_30", "input_double_register_31"]
    in_id, in_types = types_of(r.request("I", ",".join(in_names).encode("ascii")))
    expect(in_types == ["INT32", "DOUBLE"] and in_id != 0, "input recipe answered %r %r" % (in_id, in_types))

    other = Rtde(port)
    other.request("V", struct.pack(">H", 2))
    taken_id, taken = types_of(other.request("I", b"input_int_register_30"))
    expect(taken == ["IN_USE"], "a second client got %r for a held register" % taken)

    started = r.request("S")
    expect(started == b"\x01", "start answered %r" % started)
    r.send("U", struct.pack(">Bid", in_id, 1234, 2.5))
    fmt = ">B" + "".join(TYPES[t][1:] for t in out_types)
    for _ in range(5):
        cmd, body = r.recv()
        while cmd != "U":
            cmd, body = r.recv()
        expect(len(body) == struct.calcsize(fmt), "data package of %d bytes, recipe needs %d" %
               (len(body), struct.calcsize(fmt)))
        values = struct.unpack(fmt, body)
        expect(values[0] == out_id, "data package for recipe %d" % values[0])
        expect(values[1] >= 42.0, "timestamp %r below the boot time" % values[1])
    q = values[1 + 1 + 6 + 6 + 6 + 6 + 6: 1 + 1 + 6 + 6 + 6 + 6 + 6 + 6]
    expect(abs(q[0] - 0.1) < 1e-12 and abs(q[5] - 0.6) < 1e-12, "actual_q %r" % (q,))
    readback = values[-97]
    expect(readback == 1234, "input_int_register_30 read back as %r" % readback)
    paused = r.request("P")
    expect(paused == b"\x01", "pause answered %r" % paused)
    print("ok")


if __name__ == "__main__":
    main()
