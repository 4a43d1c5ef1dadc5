"""The Python package: Env's observations and types, determinism, metrics equal to the command
line's, a Python tracker through run() and Env, the examples, and bad input. Short scenarios
written into tmp_path keep the whole file to well under two minutes on two cores."""

import os
import pathlib
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import followsim

SOURCE = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("FOLLOWSIM_BINARY", str(SOURCE / "build" / "tools" / "followsim"))

# A red-shirted target walking away and across, and someone crossing behind it.
SCENARIO = """name: {name}
seed: 3
duration: {duration}
world: hall
camera: {{width: {width}, height: {height}, rate_hz: 10}}
tracker: {{type: {tracker}}}
controller: {{follow_distance: 1.5}}
people:
  - id: target
    target: true
    clothes: {{shirt: [0.8, 0.1, 0.1], pants: [0.1, 0.1, 0.3]}}
    start: [2.5, 0]
    path:
      - {{to: [5, 0.8], speed: 0.8}}
  - id: other
    clothes: {{shirt: [0.1, 0.6, 0.2], pants: [0.2, 0.2, 0.2]}}
    start: [5, -2]
    path:
      - {{to: [5, 2], speed: 0.7}}
"""


def scenario(tmp_path, name="py_short", duration=1.5, tracker="oracle", width=160, height=120):
    path = tmp_path / f"{name}.yaml"
    path.write_text(SCENARIO.format(name=name, duration=duration, tracker=tracker, width=width, height=height))
    return path


def run_episode(env, actions, seed=None):
    """Every observation's bytes and every info of an episode driven by `actions` (cycled)."""
    obs, info = env.reset(seed=seed)
    frames = [(obs["left"].tobytes(), obs["right"].tobytes(), obs["depth"].tobytes())]
    infos = [info]
    for k in range(env.tick_count):
        obs, reward, terminated, truncated, info = env.step(actions[k % len(actions)])
        frames.append((obs["left"].tobytes(), obs["right"].tobytes(), obs["depth"].tobytes()))
        infos.append(info)
        if truncated:
            break
    return frames, infos


def test_reset_and_step_give_documented_shapes_and_types(tmp_path):
    env = followsim.Env(scenario(tmp_path), depth=True)
    obs, info = env.reset()
    assert set(obs) == {"left", "right", "depth", "odometry", "time"}
    for key in ("left", "right"):
        assert obs[key].shape == (120, 160, 3) and obs[key].dtype == np.uint8
        assert not obs[key].flags.writeable
    assert obs["depth"].shape == (120, 160) and obs["depth"].dtype == np.float32
    assert set(obs["odometry"]) == {"x", "y", "yaw", "v", "omega"}
    assert obs["time"] == 0.0
    # BGR: the target's red shirt is high in channel 2, low in channel 0.
    box = [int(v) for v in info["truth"]["target_box"]]
    x, y, w, h = box
    shirt = obs["left"][y + h // 4: y + h // 2, x + w // 3: x + 2 * w // 3].reshape(-1, 3).mean(axis=0)
    assert shirt[2] > 2 * shirt[0], shirt
    # The depth of the target's pixels is about its distance.
    assert abs(float(np.median(obs["depth"][y + h // 4: y + h // 2, x + w // 3: x + 2 * w // 3])) - 2.5) < 0.5

    truth = info["truth"]
    assert truth["target"] == 0 and truth["target_id"] == "target"
    assert [p["id"] for p in truth["people"]] == ["target", "other"]
    assert truth["people"][0]["is_target"] and not truth["people"][1]["is_target"]
    assert abs(truth["target_distance"] - 2.5) < 0.2
    assert "command" not in info

    obs, reward, terminated, truncated, info = env.step(None)
    assert isinstance(reward, float) and terminated is False and truncated is False
    assert obs["time"] == pytest.approx(0.1)
    assert info["tick"] == 1 and len(info["command"]) == 2
    assert info["follower_mode"] != "external"
    assert info["estimate"]["seen"]  # the oracle sees the target from the first frame

    obs, reward, terminated, truncated, info = env.step((0.4, -0.2))
    assert info["command"] == (0.4, -0.2) and info["follower_mode"] == "external"

    given = {"box": (60.0, 30.0, 20.0, 60.0), "position": (0.1, 0.0, 2.4)}
    obs, reward, terminated, truncated, info = env.step(given)
    assert info["estimate"] == {"seen": True, "box": given["box"], "position": given["position"],
                                "confidence": 1.0, "state": "tracking"}
    obs, reward, terminated, truncated, info = env.step(followsim.Estimate(seen=False))
    assert info["estimate"]["seen"] is False and info["estimate"]["state"] == "lost"

    # The default reward, from the truth of the tick reached.
    truth = info["truth"]
    expected = -abs(truth["target_distance"] - 1.5) - (truth["target_visible_fraction"] < 0.3) * 1.0 \
        - (truth["contacts"] > 0) * 10.0
    assert reward == pytest.approx(expected)
    env.close()


def test_episode_ends_truncated_after_every_tick(tmp_path):
    env = followsim.Env(scenario(tmp_path, duration=0.5), reward_fn=lambda obs, info: 7.0)
    env.reset()
    steps, truncated = 0, False
    while not truncated:
        obs, reward, terminated, truncated, info = env.step(None)
        steps += 1
        assert reward == 7.0
    assert steps == env.tick_count == 6
    with pytest.raises(RuntimeError, match="reset"):
        env.step(None)
    env.reset()  # and it starts again
    env.close()


def test_other_python_threads_run_while_the_loop_renders(tmp_path):
    # Long enough (46 ticks) that the call lasts well over 0.15 s on an idle machine too.
    path = scenario(tmp_path, duration=4.5)
    stop, count = threading.Event(), [0]

    def spin():
        while not stop.is_set():
            count[0] += 1

    thread = threading.Thread(target=spin)
    thread.start()
    try:
        start, first = time.perf_counter(), count[0]
        time.sleep(0.2)  # the spinner's own pace, the GIL free
        rate = (count[0] - first) / (time.perf_counter() - start)
        start, first = time.perf_counter(), count[0]
        followsim.run(path, out=tmp_path / "out", thumbnails=False)  # 46 ticks in one call
        elapsed, during = time.perf_counter() - start, count[0] - first
    finally:
        stop.set()
        thread.join()
    # Holding the GIL would leave the spinner a switch interval (5 ms) or two, a few % at most.
    assert elapsed > 0.15 and during > 0.15 * rate * elapsed, (during, rate, elapsed)


def test_same_seed_and_actions_give_the_same_bytes(tmp_path):
    path = scenario(tmp_path, duration=1.0)
    actions = [None, (0.3, 0.2), {"box": (70, 30, 20, 60)}, None, (0.0, -0.3)]
    a, info_a = run_episode(followsim.Env(path, depth=True), actions, seed=11)
    b, info_b = run_episode(followsim.Env(path, depth=True), actions, seed=11)
    assert a == b
    assert info_a == info_b
    assert a[0] != a[5]  # the pictures do change while the robot and people move
    # The oracle's noise comes from the seed: another seed, other estimates.
    noisy = scenario(tmp_path, name="noisy", duration=1.0)
    noisy.write_text(noisy.read_text().replace("{type: oracle}", "{type: oracle, oracle: {box_noise_px: 4}}"))
    _, info_c = run_episode(followsim.Env(noisy, depth=True), [None], seed=11)
    _, info_d = run_episode(followsim.Env(noisy, depth=True), [None], seed=11)
    _, info_e = run_episode(followsim.Env(noisy, depth=True), [None], seed=12)
    assert info_c == info_d
    assert [i.get("estimate") for i in info_c] != [i.get("estimate") for i in info_e]


def test_metrics_and_files_equal_the_command_lines(tmp_path):
    # The stereo tracker: the command line runs it on its own thread, Env in line.
    path = scenario(tmp_path, name="py_cli", duration=2.5, tracker="stereo", width=320, height=240)
    cli = tmp_path / "cli"
    subprocess.run([BINARY, "run", str(path), "--out", str(cli)], check=True, capture_output=True)
    import json
    cli_metrics = json.loads((cli / "metrics.json").read_text())

    env = followsim.Env(path)
    env.reset()
    truncated = False
    while not truncated:
        _, _, _, truncated, _ = env.step(None)
    assert env.metrics() == cli_metrics["metrics"]
    assert env.metrics()["tracking"]["precision_50px"] > 0.5  # the tracker did follow its target
    env.close()

    py = tmp_path / "py"
    result = followsim.run(path, out=py)
    assert result == cli_metrics
    for name in ("metrics.json", "timeline.csv"):
        assert (py / name).read_bytes() == (cli / name).read_bytes(), name
    for name in ("cost.json", "precision.png", "success.png"):
        assert (py / name).is_file(), name
    assert sorted(p.name for p in (py / "thumbs").iterdir()) == sorted(p.name for p in (cli / "thumbs").iterdir())


class BoxKeeper:
    """Reports the first box every frame, without a position: the loop measures its range."""

    def __init__(self):
        self.calls = []

    def init(self, frame, box, odometry):
        assert frame["left"].shape == (120, 160, 3) and frame["right"].dtype == np.uint8
        assert set(odometry) == {"x", "y", "yaw", "v", "omega"}
        self.box = box
        self.calls.append(("init", frame["index"]))

    def update(self, frame, odometry):
        self.calls.append(("update", frame["index"]))
        return followsim.Estimate(box=self.box, confidence=0.8)


def test_python_tracker_drives_run_and_env(tmp_path):
    path = scenario(tmp_path)
    tracker = BoxKeeper()
    result = followsim.run(path, tracker=tracker, out=tmp_path / "out", thumbnails=False)
    assert result["tracker"] == "python:BoxKeeper"
    assert tracker.calls[0] == ("init", 0)
    assert tracker.calls[1:] == [("update", k) for k in range(16)]
    rows = (tmp_path / "out" / "timeline.csv").read_text().splitlines()
    assert len(rows) == 1 + 16
    header = rows[0].split(",")
    row = dict(zip(header, rows[5].split(",")))
    assert row["est_state"] == "tracking" and float(row["est_confidence"]) == pytest.approx(0.8)
    # Range from the stereo module: the target about 2.5 m ahead, a metre in front of the camera.
    assert 1.5 < float(row["est_pz"]) < 3.5, row
    assert not (tmp_path / "out" / "thumbs").exists()

    env_tracker = BoxKeeper()
    env = followsim.Env(path, tracker=env_tracker)
    env.reset()
    env.step(None)
    env.step((0.1, 0.0))  # the scenario's tracker still runs under wheel commands
    _, _, _, _, info = env.step({"box": (1, 2, 3, 4)})  # an estimate stands in for it
    assert env_tracker.calls == [("init", 0), ("update", 0), ("update", 1)]
    assert env.tracker == "python:BoxKeeper"
    assert info["estimate"]["box"] == (1.0, 2.0, 3.0, 4.0)


class Raises:
    def init(self, frame, box, odometry):
        self.n = 0

    def update(self, frame, odometry):
        self.n += 1
        if self.n == 4:
            raise ValueError("no target in frame four")
        return {"box": (10, 10, 20, 40)}


def test_tracker_that_raises_is_a_clear_error_and_writes_nothing_half(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(followsim.TrackerError, match="no target in frame four") as error:
        followsim.run(scenario(tmp_path), tracker=Raises(), out=out)
    assert "Raises.update() at frame 3" in str(error.value)
    assert isinstance(error.value.__cause__, ValueError)
    left = sorted(p.name for p in out.rglob("*"))
    assert "metrics.json" not in left and "timeline.csv" not in left, left
    assert not [p for p in left if p.endswith(".partial")], left

    class BadEstimate(Raises):
        def update(self, frame, odometry):
            return {"box": (1, 2, 3)}

    with pytest.raises(followsim.TrackerError, match=r"box \(x, y, w, h\) must be 4 numbers"):
        followsim.run(scenario(tmp_path), tracker=BadEstimate(), out=tmp_path / "bad")

    with pytest.raises(TypeError, match="init"):
        followsim.Env(scenario(tmp_path), tracker=object())


def test_bad_input_is_a_clear_exception(tmp_path):
    missing = tmp_path / "missing.yaml"
    with pytest.raises(followsim.ScenarioError, match="missing.yaml"):
        followsim.Env(missing)
    with pytest.raises(followsim.ScenarioError, match="missing.yaml"):
        followsim.run(missing, out=tmp_path / "out")
    assert not (tmp_path / "out").exists()
    typo = scenario(tmp_path, name="typo")
    typo.write_text(typo.read_text().replace("duration:", "durration:"))
    with pytest.raises(followsim.ScenarioError, match=r"typo.yaml:\d+:\d+: .*durration"):
        followsim.Env(typo)
    with pytest.raises(ValueError, match="unknown tracker|known"):
        followsim.Env(scenario(tmp_path), tracker="no-such-tracker").reset()

    env = followsim.Env(scenario(tmp_path))
    with pytest.raises(RuntimeError, match="reset"):
        env.step(None)
    env.reset()
    with pytest.raises(ValueError, match=r"wheel commands \(v, omega\)"):
        env.step((1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match="must be finite"):
        env.step((float("nan"), 0.0))
    with pytest.raises(ValueError, match="unknown estimate key 'bx'"):
        env.step({"bx": (1, 2, 3, 4)})
    with pytest.raises(ValueError, match="state must be"):
        env.step({"box": (1, 2, 3, 4), "state": "gone"})
    env.step(None)  # a refused action changes nothing
    env.close()


def test_examples_run(tmp_path):
    path = scenario(tmp_path, name="example", duration=1.5)
    environment = dict(os.environ)
    examples = SOURCE / "tools" / "python" / "examples"
    drive = subprocess.run([sys.executable, str(examples / "drive_from_images.py"), str(path), "--steps", "15"],
                           check=True, capture_output=True, text=True, env=environment)
    assert "following" in drive.stdout and "rms_error_m" in drive.stdout
    csrt = subprocess.run([sys.executable, str(examples / "csrt_tracker.py"), str(path), "--out",
                           str(tmp_path / "csrt")], check=True, capture_output=True, text=True, env=environment)
    assert "python:CsrtTracker" in csrt.stdout
    assert (tmp_path / "csrt" / "metrics.json").is_file()
