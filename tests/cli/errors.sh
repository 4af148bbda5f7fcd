# Bad input: exit status 2, a 'vsx: ' message on stderr that says what is
# wrong (FILE:LINE for presets), nothing on stdout
. tests/cli/lib.sh

mk() { printf "$2" >"$T/$1"; }

# --- values through -s ---------------------------------------------------------------------
err 2 "unknown key 'k_x'" report -s k_x=1
err_re 2 "k_s must be > 0 Nm/rad.*got -3" report -s k_s=-3
err_re 2 "k_s must be > 0 Nm/rad.*got 0" report -s k_s=0
for v in nan NaN inf -inf infinity 1e999 -1e999 0x10 5abc '' ' '; do
	err_re 2 "-s k_s=$v: k_s must be a finite number" report -s "k_s=$v"
done
err_re 2 "k_pi must be >= 0.*got -1" report -s k_pi=-1
err_re 2 "I_o must be > 0" report -s I_o=0
err_re 2 "freq_hz must be > 0 Hz" report -s freq_hz=0
err_re 2 "amp_deg must be .*180.*got 200" report -s amp_deg=200
err_re 2 "periods must be" report -s periods=0
err_re 2 "periods must be a whole number" report -s periods=1.5
err 2 "topology must be sea, pea, sopea, sipea or siopea, got 'xyz'" report -s topology=xyz
err 2 "gravity must be on or off, got 'maybe'" report -s gravity=maybe
err 2 "input_inertia must be on or off" report -s input_inertia=2
err 2 "trajectory must be sine, harmonics or file" report -s trajectory=square
err 2 "harmonics" report -s trajectory=harmonics -s harmonics=abc
err 2 "harmonics" report -s trajectory=harmonics -s harmonics=10/nan
err 2 "expected KEY=VALUE, got 'k_s'" report -s k_s
err 2 "unknown key" report -s =5
err 2 "-s needs a value" report -s
err 2 "-s needs a value" report -s=
# -s=KEY=VALUE is --set=KEY=VALUE
ok report -s=k_s=60 && is "report -s=k_s=60" "$(val k_s)" 60
# every command that takes -s checks it
for c in bode laws; do
	err_re 2 "k_s must be > 0 Nm/rad.*got -3" $c -s k_s=-3
	err 2 "unknown key 'k_x'" $c -s k_x=1
done
err_re 2 "k_s must be > 0 Nm/rad.*got -3" map -s k_s=-3 --x k_pi:1:2:2
err 2 "unknown key 'k_x'" map -s k_x=1 --x k_s:1:2:2

# --- presets: FILE:LINE -------------------------------------------------------------------------
mk unknown.preset '# comment\n[stiffness]\nk_s = 50\nk_x = 3\n'
err 2 "$T/unknown.preset:4: unknown key 'k_x'" report "$T/unknown.preset"
mk neg.preset '[stiffness]\nk_s = -3\n'
err_re 2 "neg.preset:2: k_s must be > 0 Nm/rad.*got -3" report "$T/neg.preset"
for v in nan inf 1e999; do
	mk "v.preset" "[model]\nm_o = 1\n[stiffness]\nk_s = $v\n"
	err_re 2 "v.preset:4: k_s must be a finite number.*$v" report "$T/v.preset"
done
mk sect.preset '[foo]\nk_s = 1\n'
err 2 "sect.preset:2:" report "$T/sect.preset"
mk wrong.preset '[model]\nk_s = 1\n'
err 2 "wrong.preset:2: key 'k_s' belongs in [stiffness]" report "$T/wrong.preset"
mk nosect.preset 'k_s = 1\n'
err 2 "nosect.preset:1:" report "$T/nosect.preset"
mk garbage.preset '[model]\nthis is no key\n'
err 2 "garbage.preset:2:" report "$T/garbage.preset"
mk dup.preset '[stiffness]\nk_s = 1\nk_s = 2\n'
err 2 "dup.preset:3: duplicate key 'k_s'" report "$T/dup.preset"
mk topo.preset '[model]\ntopology = xyz\n'
err 2 "topo.preset:2: topology must be" report "$T/topo.preset"
mk outkey.preset '[output]\noutputs = report\nbogus = 1\n'
err 2 "outkey.preset:3: unknown key 'bogus' in [output]" batch "$T/outkey.preset" -o "$T/o1"
mk outkind.preset '[output]\noutputs = report, plot\n'
err 2 "outkind.preset:2:" batch "$T/outkind.preset" -o "$T/o1"
err 2 "$T/missing.preset: No such file or directory" report "$T/missing.preset"
err 2 "missing.preset" bode "$T/missing.preset"
err 2 "missing.preset" map "$T/missing.preset" --x k_s:1:2:2
err 2 "missing.preset" laws "$T/missing.preset"
err 2 "missing.preset" batch "$T/missing.preset"
mkdir "$T/dir.preset"
err 2 "dir.preset: is a directory" report "$T/dir.preset"
err 2 "not a regular file" report /dev/null
: >"$T/empty.preset"
err 2 "empty.preset: empty preset" report "$T/empty.preset"
mk comments.preset '# nothing but comments\n; and sections\n[model]\n[stiffness]\n'
err 2 "comments.preset: empty preset" report "$T/comments.preset"
err 2 "one preset only" report "$T/neg.preset" "$T/empty.preset"
printf '[model]\n\0\n' >"$T/binary.preset"
err 2 "binary.preset" report "$T/binary.preset"

# --- trajectory files ------------------------------------------------------------------------------
printf '1\n2\n3\n' >"$T/few.csv"
err_re 2 "few.csv: 3 samples, at least [0-9]+ needed" report -s trajectory=file -s trajectory_file="$T/few.csv"
err_re 2 "few.csv: 3 samples" map -s trajectory=file -s trajectory_file="$T/few.csv" --x k_s:1:2:2
: >"$T/none.csv"
err_re 2 "none.csv: 0 samples" report -s trajectory=file -s trajectory_file="$T/none.csv"
printf 'q\n1\n2\nabc\n4\n5\n6\n7\n8\n9\n' >"$T/word.csv"
err 2 "word.csv:4: not a number" report -s trajectory=file -s trajectory_file="$T/word.csv"
awk 'BEGIN { for (i = 0; i < 16; i++) print (i == 5 ? 200 : 1) }' >"$T/big.csv"
err 2 "big.csv:6:" report -s trajectory=file -s trajectory_file="$T/big.csv"
err 2 "nofile.csv: No such file or directory" report -s trajectory=file -s trajectory_file="$T/nofile.csv"
err 2 "trajectory = file needs trajectory_file" report -s trajectory=file
mk fewp.preset '[trajectory]\ntrajectory = file\ntrajectory_file = few.csv\n'
err 2 "few.csv: 3 samples" report "$T/fewp.preset"

# --- options -----------------------------------------------------------------------------------------
for c in report bode map laws batch; do
	err 2 "$c: unknown option '--bogus'" $c --bogus
	err 2 "unknown option '-q'" $c -q
done
# an option one slip away is named, among the command's own only
for c in report bode map laws batch; do
	err 2 "$c: unknown option '--formt' (did you mean '--format'?)" $c --formt
done
err 2 "plot: unknown option '--widht' (did you mean '--width'?)" plot bode --widht 50
err 2 "plot: unknown option '--colour' (did you mean '--color'?)" plot bode --colour
err 2 "report: unknown option '--points' (see vsx report --help)" report --points 3
err 2 "unknown option '--points'" report --points 3
err 2 "unknown option '--x'" bode --x k_s:1:2:2
err 2 "unknown option '--from'" map --from 1 --x k_s:1:2:2
err 2 "unknown option '-s'" batch -s k_s=1 "$T/neg.preset"
err 2 "--format must be tsv or csv, got 'xml'" report --format xml
err 2 "--format" bode --format
err 2 "unknown command or option 'frobnicate'" frobnicate report
err 2 "batch: name at least one preset" batch
err 2 "batch: name at least one preset" batch -o "$T/o2"

# --- bode and laws grids ----------------------------------------------------------------------------
for c in bode laws; do
	err 2 "--from must be a frequency from 1e-06 to 1e+06 Hz, got '0'" $c --from 0
	err 2 "--from must be a frequency from 1e-06 to 1e+06 Hz, got '-1'" $c --from -1
	err 2 "--from must be a frequency from 1e-06 to 1e+06 Hz, got 'abc'" $c --from abc
	err 2 "--to must be a frequency from 1e-06 to 1e+06 Hz, got 'nan'" $c --to nan
	err 2 "--to must be a frequency from 1e-06 to 1e+06 Hz, got '1e999'" $c --to 1e999
	err 2 "--points must be a whole number" $c --points 0
	err 2 "--points must be a whole number" $c --points 1.5
	err 2 "--points must be a whole number" $c --points abc
	err 2 "--points must be a whole number" $c --points 2000000
	err 2 "--points needs a value" $c --points
	err 2 "--from must be below --to" $c --from 5 --to 1
	err 2 "--from must be below --to" $c --from 2 --to 2 --points 3
	# N = 1 with FROM != TO: one point cannot span a range (as for map)
	err 2 "$c:" $c --from 1 --to 2 --points 1
done

# --- map grids ------------------------------------------------------------------------------------------
err 2 "map: --x KEY:FROM:TO:N is required" map
err 2 "map: --x KEY:FROM:TO:N is required" map --y k_s:1:2:2
err 2 "map: --z needs --y" map --x k_s:1:2:2 --z k_pi:1:2:2
for spec in k_s k_s:1 k_s:1:2 k_s:1:2:3:4 :1:2:3 k_s::2:3; do
	err_re 2 "--x: grid.*(KEY:FROM:TO:N|FROM and TO|unknown key)" map --x "$spec"
done
err 2 "grid must be KEY:FROM:TO:N, got 'k_s:1:2'" map --x k_s:1:2
err 2 "grid: unknown key 'k_x'" map --x k_x:1:2:3
err 2 "--y: grid: unknown key 'k_x'" map --x k_s:1:2:2 --y k_x:1:2:3
err 2 "--z: grid must be" map --x k_s:1:2:2 --y k_po:1:2:2 --z k_pi
err 2 "d_s cannot be varied" map --x d_s:0:1:2
err 2 "topology cannot be varied" map --x topology:1:2:2
err 2 "FROM and TO must be finite numbers" map --x k_s:a:2:2
err 2 "FROM and TO must be finite numbers" map --x k_s:1:nan:2
err 2 "FROM and TO must be finite numbers" map --x k_s:1:inf:2
err 2 "FROM and TO must be finite numbers" map --x k_s:1:1e999:2
err 2 "N must be a whole number >= 1, got '0'" map --x k_s:1:2:0
err 2 "N must be a whole number >= 1, got '2.5'" map --x k_s:1:2:2.5
err 2 "N must be a whole number >= 1" map --x k_s:1:2:-3
err 2 "grid k_s: N = 1 needs FROM = TO" map --x k_s:1:2:1
err 2 "grid k_pi: N = 1 needs FROM = TO" map -s topology=sipea --x k_s:1:2:2 --y k_pi:5:6:1
err_re 2 "exceeds the limit" map --x k_s:1:2:100000000
err_re 2 "grid.*exceeds the limit" map -s topology=siopea --x k_s:1:2:100000 --y k_pi:1:2:100000 --z k_po:1:2:100000 --axis freq_hz:1:2:2
# the grid's ends are checked like -s values
err_re 2 "grid: k_s must be > 0 Nm/rad.*got 0" map --x k_s:0:20:2
err_re 2 "grid: k_s must be > 0 Nm/rad.*got -3" map --x k_s:10:-3:2
err_re 2 "grid: freq_hz must be > 0" map --x freq_hz:0:1:2
err_re 2 "grid: amp_deg must be" map --x amp_deg:1:200:2
err 2 "grid: k_s given twice" map --x k_s:1:2:2 --y k_s:3:4:2
# a grid key the topology lacks
err 2 "grid: k_pi has no effect on topology sea" map --x k_pi:10:20:2
err 2 "grid: k_po has no effect on topology sea" map --x k_s:10:20:2 --y k_po:10:20:2
err 2 "grid: k_p has no effect on topology sea" map --x k_p:10:20:2
err 2 "grid: k_s has no effect on topology pea" map -s topology=pea --x k_s:10:20:2
err 2 "grid: k_po has no effect on topology sipea" map -s topology=sipea --x k_po:10:20:2
err 2 "grid: k_pi has no effect on topology sopea" map -s topology=sopea --x k_pi:10:20:2
err 2 "grid: k_p has no effect on topology siopea" map -s topology=siopea --x k_p:10:20:2
err 2 "grid: amp_deg has no effect with trajectory = harmonics" map -s trajectory=harmonics -s harmonics=5/0 --x amp_deg:1:2:2
err 2 "--threads must be a whole number" map --x k_s:1:2:2 --threads 0
err 2 "--threads must be a whole number" map --x k_s:1:2:2 --threads x

finish
