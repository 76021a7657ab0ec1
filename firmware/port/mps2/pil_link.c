/*
 * Framing of the PIL link on the image's side (pil_proto.h), on the byte
 * channel of mps2_mbox.c: hunts for the
 * two sync bytes, takes the length, the payload and the CRC. A frame whose
 * length is out of range or whose CRC does not match is reported to the
 * caller, which answers with a NAK instead of acting on it.
 */
#include "pil_link.h"

#include "mps2_board.h"

static void sync_hunt(void)
{
    bool synced = false;
    uint8_t prev = 0U;
    while (!synced) {
        const uint8_t b = mps2_chan_get();
        synced = (prev == PIL_SYNC0) && (b == PIL_SYNC1);
        prev = b;
    }
}

bool pil_link_recv(uint8_t *buf, uint16_t *len)
{
    bool ok = false;
    uint8_t hdr[2];
    sync_hunt();
    hdr[0] = mps2_chan_get();
    hdr[1] = mps2_chan_get();
    const uint16_t n = (uint16_t)((uint16_t)hdr[0] | (uint16_t)((uint16_t)hdr[1] << 8U));
    if (n <= PIL_PAYLOAD_MAX) {
        uint8_t c[2];
        mps2_chan_read(buf, n);
        mps2_chan_read(c, 2U);
        const uint16_t got = (uint16_t)((uint16_t)c[0] | (uint16_t)((uint16_t)c[1] << 8U));
        const uint16_t want = pil_crc16(pil_crc16(0xFFFFU, hdr, 2U), buf, n);
        *len = n;
        ok = (got == want);
    }
    return ok;
}

void pil_link_send(const uint8_t *buf, uint16_t len)
{
    const uint8_t hdr[2] = { (uint8_t)(len & 0xFFU), (uint8_t)(len >> 8U) };
    const uint16_t crc = pil_crc16(pil_crc16(0xFFFFU, hdr, 2U), buf, len);
    const uint8_t head[4] = { PIL_SYNC0, PIL_SYNC1, hdr[0], hdr[1] };
    const uint8_t tail[2] = { (uint8_t)(crc & 0xFFU), (uint8_t)(crc >> 8U) };
    mps2_chan_write(head, 4U);
    mps2_chan_write(buf, len);
    mps2_chan_write(tail, 2U);
    mps2_chan_flush();
}
