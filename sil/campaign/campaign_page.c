/* campaign_page.c — campaign.html through sil/tools/campaign_report.py; see campaign_page.h. */
#include "campaign_page.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "data_dir.h"
#include "harness.h"

int campaign_page_write(const char *out_dir)
{
    data_dir_t data;
    char py[DATA_DIR_MAX + 32], tool[DATA_DIR_MAX + 32], dir[1100];
    data_dir_find(&data);
    data_dir_python(&data, py, sizeof py);
    (void)data_dir_path(&data, DATA_TOOLS, "campaign_report.py", tool, sizeof tool);
    snprintf(dir, sizeof dir, "%s", out_dir);
    if (access(py, X_OK) != 0 || access(tool, R_OK) != 0) {
        fprintf(stderr, "ade-sil: note: campaign.html skipped (%s or %s missing; run 'make deps')\n", py,
                tool);
        return 1;
    }
    /* -B: an installed copy's tools folder is not ours to write __pycache__ into. */
    char *const argv[] = { py, "-B", tool, dir, NULL };
    if (harness_run_tool(argv) != 0) {
        fprintf(stderr, "ade-sil: warning: %s failed for %s\n", tool, out_dir);
        return -1;
    }
    return 0;
}
