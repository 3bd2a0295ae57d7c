#!/usr/bin/python3
"""Debian's pymodbus as the Modbus RTU slave (a stand-in 2F-85) for slipsim's RobotiqModbusLink.

Usage: pymodbus_server_check.py DEVICE
Serves slave 9 on DEVICE: input registers 0x07D0.. hold an active gripper's status (B900 00FF
BD12: contact while closing, gPR 255, gPO 0xBD, gCU 0x12); every write to the holding registers
is printed as `write ADDRESS VALUE...` (decimal) on stdout. Runs until killed.
"""
import sys

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext
from pymodbus.server import StartSerialServer
from pymodbus.transaction import ModbusRtuFramer


class LoggingBlock(ModbusSequentialDataBlock):
    def setValues(self, address, values):
        super().setValues(address, values)
        print("write %d %s" % (address, " ".join(str(v) for v in values)), flush=True)


def main():
    if len(sys.argv) != 2:
        print("usage: pymodbus_server_check.py DEVICE", file=sys.stderr)
        return 2
    status = ModbusSequentialDataBlock(0, [0] * 2100)
    status.setValues(0x07D0, [0xB900, 0x00FF, 0xBD12])
    slave = ModbusSlaveContext(hr=LoggingBlock(0, [0] * 2100), ir=status, zero_mode=True)
    print("serving", flush=True)
    StartSerialServer(context=ModbusServerContext(slaves={9: slave}, single=False), framer=ModbusRtuFramer,
                      port=sys.argv[1], baudrate=115200, bytesize=8, parity="N", stopbits=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
