#!/usr/bin/python3
"""Debian's pymodbus as the Modbus RTU master of slipsim's simulated 2F-85 (an independent peer).

Usage: pymodbus_client_check.py DEVICE
Reads the status block with FC04 and FC03, writes a request with FC16, asks for a register
outside the map; prints one line per exchange for the calling test to check. Exit 0 when every
exchange got a reply, 1 otherwise (with the reason on stderr).
"""
import sys

from pymodbus.client import ModbusSerialClient

SLAVE = 9
STATUS = 0x07D0
REQUEST = 0x03E8


def main():
    if len(sys.argv) != 2:
        print("usage: pymodbus_client_check.py DEVICE", file=sys.stderr)
        return 2
    client = ModbusSerialClient(port=sys.argv[1], baudrate=115200, bytesize=8, parity="N", stopbits=1, timeout=1)
    if not client.connect():
        print(f"pymodbus: cannot open {sys.argv[1]}", file=sys.stderr)
        return 1
    try:
        fc04 = client.read_input_registers(STATUS, 3, slave=SLAVE)
        if fc04.isError():
            print(f"pymodbus: FC04 failed: {fc04}", file=sys.stderr)
            return 1
        print("fc04 " + " ".join(f"{r:04X}" for r in fc04.registers))
        fc03 = client.read_holding_registers(STATUS, 3, slave=SLAVE)
        if fc03.isError():
            print(f"pymodbus: FC03 failed: {fc03}", file=sys.stderr)
            return 1
        print("fc03 " + " ".join(f"{r:04X}" for r in fc03.registers))
        # rACT + rGTO, rPR 200, rSP 10, rFR 30
        fc16 = client.write_registers(REQUEST, [0x0900, 0x00C8, 0x0A1E], slave=SLAVE)
        if fc16.isError():
            print(f"pymodbus: FC16 failed: {fc16}", file=sys.stderr)
            return 1
        print(f"fc16 {fc16.address:04X} {fc16.count}")
        outside = client.read_input_registers(0x0100, 1, slave=SLAVE)
        if not outside.isError():
            print("pymodbus: a read outside the map got data", file=sys.stderr)
            return 1
        print(f"exception {outside.exception_code}")
    finally:
        client.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
