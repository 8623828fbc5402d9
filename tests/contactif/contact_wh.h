/* SPDX-License-Identifier: BSD-3-Clause */
/* test_contact_if only (force-included): the contact rule's r h bound as a
 * variable the test sets, so that one binary can halve the pieces. */
#ifndef GW_TEST_CONTACT_WH_H
#define GW_TEST_CONTACT_WH_H
extern double gw_test_contact_wh;
#define GWI_CONTACT_WH ((gw_real)gw_test_contact_wh)
#endif
