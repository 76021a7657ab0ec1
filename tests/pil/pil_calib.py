#!/usr/bin/env python3
"""pil_calib.py IMAGE [SHIFT] — the PIL image on its own (no harness): boots it
under QEMU (mps2-an386, -icount shift=SHIFT, default 6 as ade-sil --ade pil:
sil/harness/transport/pil_options.h) with the mailbox of firmware/port/mps2/
mps2_mbox.c, says HELLO, times loops of known length with CALIB and checks the
cost counter's scale (one SysTick count = 40 / 2^SHIFT instructions: 40 at
shift 0, 0.625 at shift 6; the loop is 2 instructions an iteration), then reads
STATS. Prints one line per figure; exit 1 when a figure is off."""
import mmap
import os
import select
import struct
import subprocess
import sys
import tempfile

SHIFT = int(sys.argv[2]) if len(sys.argv) > 2 else 6
MAGIC, RING, IN_OFF = 0x4D4C4950, 8192, 0x100
OUT_OFF = IN_OFF + RING


def crc16(data, crc=0xFFFF):
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) & 0xFFFF if crc & 0x8000 else (crc << 1) & 0xFFFF
    return crc


class Board:
    def __init__(self, image):
        fd, self.path = tempfile.mkstemp(prefix="ade-sil-pil-calib-", dir="/dev/shm" if os.access("/dev/shm", os.W_OK) else None)
        os.ftruncate(fd, 16 << 20)
        self.m = mmap.mmap(fd, 16 << 20)
        os.close(fd)
        self.m[0:4] = struct.pack("<I", MAGIC)
        self.in_head = self.out_tail = 0
        self.q = subprocess.Popen(
            ["qemu-system-arm", "-M", "mps2-an386,memory-backend=m", "-object",
             "memory-backend-file,id=m,mem-path=%s,size=16M,share=on" % self.path, "-nodefaults",
             "-display", "none", "-monitor", "none", "-nic", "none", "-serial", "stdio",
             "-icount", "shift=%d" % SHIFT, "-kernel", image],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)

    def word(self, i, v=None):
        if v is None:
            return struct.unpack_from("<I", self.m, 4 * i)[0]
        struct.pack_into("<I", self.m, 4 * i, v)
        return v

    def ask(self, payload):
        hdr = struct.pack("<H", len(payload))
        frame = b"\xa5\x5a" + hdr + payload + struct.pack("<H", crc16(hdr + payload))
        for k, b in enumerate(frame):
            self.m[IN_OFF + (self.in_head + k) % RING] = b
        self.in_head += len(frame)
        self.word(1, self.in_head)
        self.q.stdin.write(b"\0")
        self.q.stdin.flush()
        buf = b""
        while True:
            if not select.select([self.q.stdout], [], [], 10)[0]:
                raise SystemExit("pil_calib: no answer from the board")
            os.read(self.q.stdout.fileno(), 256)
            head = self.word(3)
            buf += bytes(self.m[OUT_OFF + (t % RING)] for t in range(self.out_tail, head))
            self.out_tail = head
            self.word(4, head)
            if len(buf) >= 4 and len(buf) >= struct.unpack_from("<H", buf, 2)[0] + 6:
                n = struct.unpack_from("<H", buf, 2)[0]
                assert struct.unpack_from("<H", buf, 4 + n)[0] == crc16(buf[2:4 + n]), "bad CRC"
                return buf[4:4 + n]

    def close(self):
        self.q.kill()
        self.q.wait()
        os.unlink(self.path)


def main():
    b = Board(sys.argv[1])
    bad = 0
    try:
        ack = b.ask(bytes([0x01, 1]))
        wrap = struct.unpack_from("<I", ack, 3)[0] if len(ack) >= 7 else -1
        print("pil-calib: HELLO side R -> version %d side %d, timing wrapper %d counts (%.1f instructions)"
              % (ack[1], ack[2], wrap, wrap * 40.0 / (1 << SHIFT)))
        bad |= ack[:3] != bytes([0x81, 2, 1]) or not 0 < wrap < 64
        for iters in (3000, 30000, 300000):
            counts = struct.unpack_from("<I", b.ask(bytes([0x04]) + struct.pack("<I", iters)), 1)[0]
            want = 2 * iters * (1 << SHIFT) / 40.0
            ok = abs(counts - want) <= 2
            bad |= not ok
            print("pil-calib: loop of %d instructions: %d counts (want %.0f +- 2; %.3g instructions a count): %s"
                  % (2 * iters, counts, want, 40.0 / (1 << SHIFT), "ok" if ok else "FAIL"))
        st = struct.unpack_from("<IIIIII", b.ask(bytes([0x03])), 1)
        print("pil-calib: STATS steps %d, stack used %d of %d bytes" % (st[0], st[4], st[5]))
        bad |= st[0] != 0 or not 0 < st[4] < st[5]
    finally:
        b.close()
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
