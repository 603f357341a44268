"""Unit tests of qmap_farm.slurm: the task script template and the Slurm command lines and
outputs (no Slurm is run)."""

import os
import shutil
import subprocess
import tempfile
import unittest

from farm_testing import FarmTestCase

from qmap_farm import slurm

# the values render.submit gives every task script
VALUES: dict[str, slurm.TaskValue] = {
    "OUT": "/o u t", "FARM": "/o u t/.qmap-farm", "CHUNKS": "/o u t/.qmap-farm/jobs/c.txt",
    "POVRAY": "/b/povray-qmap", "OIIOTOOL": "/usr/bin/oiiotool", "SCENE_DIR": "/s",
    "POV_ARGS": ["/s/a b.ini", "+I/s/it's.pov", "-D", "Declare=X=$HOME"],
    "BASE": "fig01_", "EXT": ".png", "DIGITS": 2, "WIDTH": 96, "HEIGHT": 72}


class TaskScript(FarmTestCase):
    def test_template_is_the_file_beside_the_module(self) -> None:
        self.assertEqual(os.path.basename(slurm.TASK_TEMPLATE), "task.sh")
        text = slurm.load_task_template()
        self.assertTrue(text.startswith("#!/usr/bin/env bash\n"))
        self.assertEqual(set(slurm.PLACEHOLDER.findall(text)), set(VALUES))

    def test_missing_template_dies(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "task.sh")
            self.assertDies(slurm.load_task_template, path,
                            message=f"{path}: cannot read the task script template")

    def test_fill_quotes_for_bash(self) -> None:
        text = slurm.fill_task_script("A=@A@\nL=(@L@)\nN=@N@\n# ${X[@]}\n",
                                      {"A": "a b", "L": ["x", "it's", "$y"], "N": 7})
        self.assertEqual(text, "A='a b'\nL=(x 'it'\"'\"'s' '$y')\nN=7\n# ${X[@]}\n")

    def test_fill_needs_every_value_and_no_other(self) -> None:
        with self.assertRaisesRegex(ValueError, r"without a value: \['B'\]"):
            slurm.fill_task_script("@A@ @B@", {"A": "1"})
        with self.assertRaisesRegex(ValueError, r"without a placeholder: \['C'\]"):
            slurm.fill_task_script("@A@", {"A": "1", "C": "2"})

    @unittest.skipUnless(shutil.which("bash"), "no bash")
    def test_filled_script_is_bash_with_the_values(self) -> None:
        text = slurm.fill_task_script(slurm.load_task_template(), VALUES)
        self.assertNotIn("@OUT@", text)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "task.sh")
            slurm.write_task_script(path, slurm.load_task_template(), VALUES)
            self.assertTrue(os.access(path, os.X_OK))
            with open(path) as f:
                self.assertEqual(f.read(), text)
            self.assertEqual(subprocess.run(["bash", "-n", path]).returncode, 0)
            # the assignments, run alone, give back the values unchanged
            head = text.split("\ntask=", 1)[0]
            probe = head + '\nprintf "%s\\n" "$OUT" "$BASE" "$DIGITS" "${POV_ARGS[@]}"\n'
            out = subprocess.run(["bash", "-c", probe], capture_output=True, text=True).stdout
            self.assertEqual(out.split("\n")[:-1],
                             ["/o u t", "fig01_", "2"] + list(VALUES["POV_ARGS"]))

    @unittest.skipUnless(shutil.which("bash"), "no bash")
    def test_not_run_as_an_array_task(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "task.sh")
            slurm.write_task_script(path, slurm.load_task_template(), VALUES)
            env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
            p = subprocess.run([path], capture_output=True, text=True, env=env)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("not run as a Slurm array task", p.stderr)


class Sbatch(FarmTestCase):
    def test_command(self) -> None:
        self.assertEqual(slurm.sbatch_command("/f/jobs/task.sh", 12, "qmap-farm-fig01", "/f", 1), [
            "sbatch", "--parsable", "--array=0-11", "--job-name=qmap-farm-fig01",
            "--cpus-per-task=1", "--ntasks=1", "--output=/f/logs/slurm-%A_%a.out",
            "--chdir=/f", "/f/jobs/task.sh"])

    def test_command_with_options(self) -> None:
        cmd = slurm.sbatch_command("/f/t.sh", 3, "j", "/f", 4, max_parallel=2,
                                   partition="gpu", time_limit="10:00",
                                   extra=["--account=x", "--qos=low"])
        self.assertEqual(cmd[2], "--array=0-2%2")
        self.assertEqual(cmd[4], "--cpus-per-task=4")
        self.assertEqual(cmd[-5:], ["--partition=gpu", "--time=10:00", "--account=x",
                                    "--qos=low", "/f/t.sh"])

    def test_job_id(self) -> None:
        self.assertEqual(slurm.parse_sbatch_job("95\n"), "95")
        self.assertEqual(slurm.parse_sbatch_job("96;cluster\n"), "96")
        self.assertIsNone(slurm.parse_sbatch_job(""))
        self.assertIsNone(slurm.parse_sbatch_job("Submitted batch job 97\n"))


class Queries(FarmTestCase):
    def test_squeue(self) -> None:
        out = "95_0 RUNNING\n95_[3-11%2] PENDING\n95_2 COMPLETING\n95_1 COMPLETED\n\nbad\n"
        self.assertEqual(slurm.parse_squeue(out), {"95_0": "RUNNING", "95_[3-11%2]": "PENDING",
                                                   "95_2": "COMPLETING"})
        self.assertEqual(slurm.parse_squeue(""), {})

    def test_sacct(self) -> None:
        out = ("95|COMPLETED|0:0\n95_0|COMPLETED|0:0\n95_5|CANCELLED by 0|0:15\n"
               "95_8|FAILED|1:0\nnonsense\n")
        self.assertEqual(slurm.parse_sacct(out), {"0": "COMPLETED exit 0:0",
                                                  "5": "CANCELLED by 0 exit 0:15",
                                                  "8": "FAILED exit 1:0"})

    def test_scontrol(self) -> None:
        out = ("JobId=96 ArrayJobId=95 ArrayTaskId=8 JobName=x JobState=FAILED Reason=x "
               "ExitCode=1:0 Other=y\n"
               "JobId=97 ArrayJobId=95 ArrayTaskId=9 JobState=COMPLETED\n"
               "JobId=95 JobState=COMPLETED ExitCode=0:0\n")
        self.assertEqual(slurm.parse_scontrol(out), {"8": "FAILED exit 1:0",
                                                     "9": "COMPLETED exit ?"})


if __name__ == "__main__":
    unittest.main()
