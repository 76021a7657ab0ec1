"""campaign_report.py: campaign.html from campaign.json (the C side writes only the JSON)."""

import json

import campaign_report
import report


def _agg(name_key, name, unsafe=0):
    return {name_key: name, "episodes": 2, "unsafe": unsafe, "detected": 2, "latency_median_ms": 170,
            "latency_max_ms": 197.5, "reactions": "controlled stop", "wheel_excess_max_m": 0.004,
            "body_travel_max_m": 0.007, "rest_after_fault_max_s": 1.0, "drive_current_after_stop_max_a": 0,
            "frames_faulted": 1500, "frames_corrupted": 10, "rejected": 9, "rejected_crc": 8}


def _episode(cls, safe=True, reason=""):
    return {"class": cls, "manoeuvre": "straight", "seed": 1, "fault_start_s": 5.0, "fault_end_s": 8.0,
            "detected": True, "detect_t_s": 5.2, "detected_by": "ADE-L cmd timeout <&>",
            "reaction": "controlled stop", "wheel_travel_m": 0.007, "wheel_allowed_m": 0.0072,
            "body_travel_m": 0.007, "body_allowed_m": 0.0072, "drive_current_after_stop_a": 0,
            "safe": safe, "reason": reason}


def _campaign(n_episodes=3, unsafe=0):
    classes = [dict(_agg("class", "cmd_loss_all", unsafe), per_manoeuvre=[_agg("manoeuvre", "straight", unsafe)])]
    eps = [_episode("cmd_loss_all") for _ in range(n_episodes)]
    if unsafe:
        eps.append(_episode("cmd_loss_all", safe=False, reason="(d) accepted a corrupted frame"))
    return {"campaign": "small <c>", "file": "x.yaml", "rule": "An episode is unsafe if ...",
            "episodes_total": len(eps), "unsafe_total": unsafe, "seeds": 1, "jobs": 2, "wall_s": 1.25,
            "classes": classes, "episodes": eps}


def test_page_has_plots_first_then_rule_and_escapes_text(tmp_path):
    (tmp_path / "campaign.json").write_text(json.dumps(_campaign()))
    page = campaign_report.write_page(tmp_path).read_text()
    assert page.index("<h2>Plots</h2>") < page.index("<h2>Rule</h2>") < page.index("<h2>Episodes</h2>")
    assert "1.2 s wall time on 2 workers" in page  # the campaign tests mask this phrase
    assert "small &lt;c&gt;" in page and "ADE-L cmd timeout &lt;&amp;&gt;" in page
    for png, _caption in campaign_report.PLOTS:
        assert (tmp_path / png).stat().st_size > 0 and f'src="{png}"' in page
    assert "http" not in page  # self-contained: nothing fetched from elsewhere


def test_long_episode_table_is_folded_and_unsafe_ones_are_shown_open(tmp_path):
    d = _campaign(n_episodes=report.FOLD_AT + 5, unsafe=1)
    page = campaign_report.render(d)
    assert f"{report.FOLD_AT + 6} episodes (click to show)" in page
    open_part = page.split("<details>")[0] if "<h3>Unsafe" not in page else page.split("<h3>Unsafe episodes</h3>")[1]
    assert "UNSAFE" in open_part.split("<details>")[0] and "accepted a corrupted frame" in page
    assert "UNSAFE OUTCOMES" in page


def test_corruption_table_lists_classes_that_corrupt(tmp_path):
    page = campaign_report.render(_campaign())
    assert "<td class=\"num\">10</td><td class=\"num\">8</td><td class=\"num\">80.000</td>" in page


def test_missing_or_bad_json_exits_1(tmp_path, capsys):
    assert campaign_report.main([str(tmp_path)]) == 1
    (tmp_path / "campaign.json").write_text("{\"classes\": []}")
    assert campaign_report.main([str(tmp_path)]) == 1
    assert "campaign_report: error" in capsys.readouterr().err
