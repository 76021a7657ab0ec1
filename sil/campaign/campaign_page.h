/* campaign_page.h — DIR/campaign.html of a campaign, made by the project's
 * Python report tooling (sil/tools/campaign_report.py, from DIR/campaign.json)
 * so that the campaign page and a run's report.html come from one place
 * (issue 20). */
#ifndef CAMPAIGN_PAGE_H
#define CAMPAIGN_PAGE_H

/* Runs the tool on out_dir (campaign.json must be written): 0 the page is
 * written; 1 the Python tooling is missing (a note on stderr: the CSV and JSON
 * are the campaign's results, the page is a view of them); -1 the tool failed
 * (a warning on stderr). */
int campaign_page_write(const char *out_dir);

#endif /* CAMPAIGN_PAGE_H */
