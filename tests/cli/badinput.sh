# Bad input as a table (issue 5, item 4): malformed presets, arguments and
# trajectory files that tests/cli/errors.sh does not already cover, each
# refused the same way: exit status 2, nothing on stdout, exactly one line
# on stderr, 'vsx: ' and the message of the table (naming the file, the
# line and the key where they apply), no control character (C0, DEL, C1)
# and nothing but UTF-8 echoed from the input (a preset, CSV or file name
# could otherwise clear or retitle the terminal), and for batch not one
# file in its -o folder.
#
# The unreadable-file cases (chmod 000) are skipped when running as root,
# who reads any file; the script says so.
. tests/cli/lib.sh

F=$T/f
mkdir -p "$F"
# fx NAME FORMAT [ARGS...]: a fixture file $F/NAME, printf FORMAT ARGS
fx() {
	fx_n=$1
	shift
	# shellcheck disable=SC2059
	printf "$@" >"$F/$fx_n"
}
# long NAME PREFIX CHAR N SUFFIX: PREFIX, N times CHAR, SUFFIX
long() {
	awk -v p="$2" -v c="$3" -v n="$4" -v s="$5" 'BEGIN {
		printf "%s", p; b = c; while (length(b) < 65536) b = b b
		for (k = n; k >= 65536; k -= 65536) printf "%s", b
		printf "%s%s", substr(b, 1, k), s }' >"$F/$1"
}
TEN_MB=10485760

# --- fixtures -------------------------------------------------------------------------
# duplicate keys
fx dupsect.preset '[stiffness]\nk_s = 1\n[model]\nm_o = 2\n[stiffness]\nk_s = 2\n'
fx dupver.preset 'version = 1\nversion = 1\n[model]\nm_o = 1\n'
fx dupout.preset '[output]\noutputs = report\noutputs = bode\n'
fx dupdamp.preset '[damping]\nd_s = 1\nd_pi = 2\nd_s = 3\n'
fx duptraj.preset '[trajectory]\nfreq_hz = 1\n\n; comment\nfreq_hz = 1\n'
# missing '='
fx noeq.preset '[stiffness]\nk_s 50\n'
fx colon.preset '[stiffness]\nk_s: 50\n'
fx nokey.preset '[model]\n= 5\n'
fx sect.preset '[stiffness\nk_s = 5\n'
fx outnoeq.preset '[output]\noutputs report\n'
# trailing junk
fx junk.preset '[stiffness]\nk_s = 50abc\n'
fx junk2.preset '[stiffness]\nk_s = 50 60\n'
fx junkf.preset '[trajectory]\nfreq_hz = 2.5Hz\n'
fx junkp.preset '[trajectory]\nperiods = 5x\n'
fx junkg.preset '[model]\ngravity = onx\n'
fx junkt.preset '[model]\ntopology = sea x\n'
fx junkh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = 10/0x\n'
fx junkbp.preset '[output]\noutputs = bode\nbode_points = 10x\n'
fx junkmx.preset '[output]\noutputs = map\nmap_x = k_s:1:2:3x\n'
# 1e999 and nan
fx bigamp.preset '[trajectory]\namp_deg = 1e999\n'
fx bigh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = 1e999/0\n'
fx bigbt.preset '[output]\noutputs = bode\nbode_to = 1e999\n'
fx nanmo.preset '[model]\nm_o = nan\n'
fx nanbf.preset '[output]\noutputs = bode\nbode_from = nan\n'
fx nanh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = 10/nan\n'
# negative or zero where not allowed
fx negds.preset '[damping]\nd_s = -1\n'
fx negii.preset '[model]\nI_i = -1\n'
fx zerof.preset '[trajectory]\nfreq_hz = 0\n'
fx negamp.preset '[trajectory]\namp_deg = -5\n'
fx zeroper.preset '[trajectory]\nperiods = 0\n'
fx negkpo.preset '[model]\ntopology = sopea\n[stiffness]\nk_po = -0.5\n'
fx zeropts.preset '[output]\noutputs = bode\nbode_points = 0\n'
fx negpts.preset '[output]\noutputs = laws\nlaws_points = -3\n'
fx zerobf.preset '[output]\noutputs = bode\nbode_from = 0\n'
fx zeromx.preset '[output]\noutputs = map\nmap_x = k_s:1:2:0\n'
fx negmx.preset '[output]\noutputs = map\nmap_x = k_s:-5:2:3\n'
fx mapz.preset '[output]\noutputs = map\nmap_x = k_s:1:2:2\nmap_z = k_po:1:2:2\n'
fx bft.preset '[output]\noutputs = bode\nbode_from = 5\nbode_to = 1\n'
# binary and control characters
head -c 4096 "$VSX" >"$F/binary.preset"
head -c 4096 "$VSX" >"$F/binary.csv"
fx png.preset '\211PNG\r\n\032\n[model]\n'
fx esc.preset '[model]\nm_o = \033[2J\033]0;vsx\007\n'
fx cr.preset '[model]\nm_o = 1\rX\n'
fx esc.csv '1\n2\n\0333\n4\n5\n6\n7\n8\n9\n'
# a NUL byte in a data line (the rest of the line must not vanish)
fx nul.csv '1\n2\n3\n4\0garbage\n5\n6\n7\n8\n9\n'
fx esckey.preset '[model]\nm_\033[2J = 1\n'
# C1 controls (U+009B as UTF-8 and as a raw byte), invalid UTF-8 (an
# overlong '/', a surrogate, 0xFF), valid UTF-8; a file name with escapes
fx c1.preset '[model]\nm_o = \302\2332J\2331m\n'
fx badutf8.preset '[model]\nm_o = 1\300\257\355\240\200\377x\n'
fx utf8.preset '[model]\nm_o = 1\303\251\342\206\222\n'
fx "$(printf 'n\033[2J.preset')" '[model]\nm_o = x\n'
# empty files and directories
: >"$F/empty.preset"
fx blank.preset '\n\n   \n\t\n'
fx hdr.csv 't_s,q_deg\n# only a header and a comment\n'
mkdir "$F/dir.preset" "$F/dir.csv"
fx dirp.preset '[trajectory]\ntrajectory = file\ntrajectory_file = dir.csv\n'
# unreadable (chmod 000 below)
fx locked.preset '[model]\nm_o = 1\n'
fx locked.csv '1\n2\n3\n4\n5\n6\n7\n8\n9\n'
fx lockedp.preset '[trajectory]\ntrajectory = file\ntrajectory_file = locked.csv\n'
chmod 000 "$F/locked.preset" "$F/locked.csv"
# 10 MB lines
long longval.preset '[stiffness]\nk_s = ' 1 $TEN_MB '\n'
long longcom.preset '[model]\n# ' x $TEN_MB '\nm_o = 1\n'
long longnonl.preset '[stiffness]\nk_s = ' 1 $TEN_MB ''
long longout.preset '[output]\noutputs = ' r $TEN_MB '\n'
long longh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = ' '1/0,' $TEN_MB '\n'
long long.csv '' 1 $TEN_MB '\n'
long long2.csv '1\n2\n3\n4\n5\n6\n7\n8\n9\n# ' x $TEN_MB '\n'
fx longp.preset '[trajectory]\ntrajectory = file\ntrajectory_file = long.csv\n'
long lineval.preset '[stiffness]\nk_s = ' 1 5000 '\n'
long linecom.preset '[model]\n# ' x 5000 '\nm_o = 1\n'
long linenonl.preset '[stiffness]\nk_s = ' 1 5000 ''
long lineh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = ' '1/0,' 5000 '\n'
: >"$F/huge.preset"
truncate -s 300M "$F/huge.preset"
: >"$F/huge.csv"
truncate -s 300M "$F/huge.csv"
fx longlist.preset '[output]\n# 64 kinds, 448 characters\noutputs = %s\n' \
	"$(awk 'BEGIN { for (i = 0; i < 64; i++) printf "%sreport", i ? ", " : "" }')"
fx longmapx.preset '[output]\noutputs = map\nmap_x = k_s:1:2:%s\n' "$(awk 'BEGIN { for (i = 0; i < 130; i++) printf "0" }')"
fx longhl.preset '[trajectory]\ntrajectory = harmonics\nharmonics = %s\n' \
	"$(awk 'BEGIN { for (i = 0; i < 600; i++) printf "%s1/0", i ? "," : "" }')"
# trajectory files: one sample, non-numbers
fx one.csv '5\n'
fx onetv.csv 't,q\n0,5\n'
fx onecom.csv '# one\nq\n5\n\n'
fx onep.preset '[trajectory]\ntrajectory = file\ntrajectory_file = one.csv\n[output]\noutputs = report\n'
fx tvjunk.csv '0,1\n1,abc\n2,3\n3,4\n4,5\n5,6\n6,7\n7,8\n8,9\n'
fx nan.csv '1\n2\nnan\n4\n5\n6\n7\n8\n9\n'
fx inf.csv '1\n2\n-inf\n4\n5\n6\n7\n8\n9\n'
fx big.csv '1\n2\n3\n1e999\n5\n6\n7\n8\n9\n'
fx hex.csv '1\n2\n0x10\n4\n5\n6\n7\n8\n9\n'
fx junk.csv '1\n2\n3x\n4\n5\n6\n7\n8\n9\n'
fx semi.csv '0;1\n1;2\n2;3\n3;4x\n4;5\n5;6\n6;7\n7;8\n8;9\n'
fx nanp.preset '[trajectory]\ntrajectory = file\ntrajectory_file = nan.csv\n[output]\noutputs = report\n'
# read wrong before: decimal commas, more fields, empty fields, a ramp,
# time stamps with a gap, an empty harmonic, a huge bode_to
fx euro.csv '0;0,0\n0,001;3,8\n0,002;7,1\n0,003;9,2\n0,004;10,0\n0,005;9,2\n0,006;7,1\n0,007;3,8\n'
fx euro1.csv '0,0\n3,8\n7,1\n9,2\n10,0\n9,2\n7,1\n3,8\n'
fx three.csv '0,0,1\n1,1,2\n2,0,3\n3,-1,4\n4,0,5\n5,1,6\n6,0,7\n7,-1,8\n'
fx emptyf.csv '0,0\n1,1\n2,\n3,-1\n4,0\n5,1\n6,0\n7,-1\n'
fx mixedf.csv '0,0\n1,1\n2\n3,-1\n4,0\n5,1\n6,0\n7,-1\n'
awk 'BEGIN { for (i = 0; i < 100; i++) printf "%.2f\n", i / 10 }' >"$F/ramp.csv"
awk 'BEGIN { for (i = 0; i < 100; i++) if (i != 50) printf "%.3f,%.3f\n", i * 0.004, 10 * sin(2 * atan2(0, -1) * i / 100) }' >"$F/gap.csv"
fx emptyh.preset '[trajectory]\ntrajectory = harmonics\nharmonics = 10/0,,5\n'
fx bt308.preset '[output]\noutputs = bode\nbode_to = 1e308\n'
mkdir -p "$F/a" "$F/b"
fx a/y.preset '[model]\nm_o = 1\n'
fx b/y.preset '[model]\nm_o = 2\n'

# names a word away from the right one
fx typo.preset '[trajectory]\nfreq = 2\n'
fx typocase.preset '[model]\ni_o = 2\n'
fx typoout.preset '[output]\noutputs = bode\nbode_point = 10\n'
fx typokind.preset '[output]\noutputs = raport\n'
fx typofmt.preset '[output]\noutputs = report\nformat = cvs\n'

# --- the table --------------------------------------------------------------------------
# NAME | FLAGS | COMMAND | ERE
# COMMAND: vsx's arguments, split at blanks, with printf %b escapes
# (\033, \0302); @ is the fixture folder. A
# batch command gets -o with an empty folder of its own. ERE: what the one
# stderr line must match after 'vsx: ' (no '|' in it; @ as above).
# FLAGS: - or nonroot (needs a user who cannot read a chmod 000 file);
# utf8 or c: run with LC_ALL=C.UTF-8 or LC_ALL=C.
# Cases that errors.sh already has (report on an empty, binary or
# directory preset, a duplicate k_s in one section, -s k_s=nan, ...) are
# not repeated.
cat >"$T/table" <<'EOF'
# duplicate key
dup-section    | - | report @/dupsect.preset | @/dupsect\.preset:6: duplicate key 'k_s'$
dup-version    | - | report @/dupver.preset | @/dupver\.preset:2: duplicate key 'version'$
dup-output     | - | batch @/dupout.preset | @/dupout\.preset:3: duplicate key 'outputs'$
dup-damping    | - | bode @/dupdamp.preset | @/dupdamp\.preset:4: duplicate key 'd_s'$
dup-traj       | - | laws @/duptraj.preset | @/duptraj\.preset:5: duplicate key 'freq_hz'$
# missing '='
noeq           | - | report @/noeq.preset | @/noeq\.preset:2: expected KEY = VALUE
noeq-colon     | - | report @/colon.preset | @/colon\.preset:2: expected KEY = VALUE
noeq-nokey     | - | report @/nokey.preset | @/nokey\.preset:2: 
noeq-section   | - | report @/sect.preset | @/sect\.preset:1: 
noeq-output    | - | batch @/outnoeq.preset | @/outnoeq\.preset:2: expected KEY = VALUE
noeq-grid      | - | map --x k_s=1:2:3 | --x: grid .*'k_s=1:2:3'
noeq-set-empty | - | bode -s = | unknown key ''
# value with trailing junk
junk-ks        | - | report @/junk.preset | @/junk\.preset:2: k_s must be a finite number, got '50abc'$
junk-space     | - | report @/junk2.preset | @/junk2\.preset:2: k_s must be a finite number, got '50 60'$
junk-unit      | - | report @/junkf.preset | @/junkf\.preset:2: freq_hz must be a finite number, got '2\.5Hz'$
junk-periods   | - | report @/junkp.preset | @/junkp\.preset:2: periods must be a whole number, got '5x'$
junk-gravity   | - | report @/junkg.preset | @/junkg\.preset:2: gravity must be on or off, got 'onx' \(did you mean 'on'\?\)$
junk-topology  | - | report @/junkt.preset | @/junkt\.preset:2: topology must be .*, got 'sea x' \(did you mean 'sea'\?\)$
junk-harmonic  | - | report @/junkh.preset | @/junkh\.preset:3: harmonics: .*'10/0x'
junk-bodepts   | - | batch @/junkbp.preset | @/junkbp\.preset:3: bode_points must be a whole number .*got '10x'$
junk-mapx      | - | batch @/junkmx.preset | @/junkmx\.preset:3: .*map_x.*'3x'
junk-set       | - | report -s amp_deg=10deg | -s amp_deg=10deg: amp_deg must be a finite number, got '10deg'$
junk-points    | - | bode --points 10x | --points must be a whole number .*got '10x'$
junk-from      | - | laws --from 1x | --from must be a frequency .*got '1x'$
junk-threads   | - | map --x k_s:1:2:2 --threads 2x | --threads must be a whole number .*got '2x'$
junk-width     | - | plot bode --width 80x | --width must be a whole number .*got '80x'$
junk-gridn     | - | map --x k_s:1:2:3x | --x: grid k_s: N must be a whole number >= 1, got '3x'$
# 1e999
big-set        | - | report -s freq_hz=1e999 | -s freq_hz=1e999: freq_hz must be a finite number, got '1e999'$
big-amp        | - | report @/bigamp.preset | @/bigamp\.preset:2: amp_deg must be a finite number, got '1e999'$
big-harmonic   | - | report @/bigh.preset | @/bigh\.preset:3: harmonics: .*'1e999
big-bodeto     | - | batch @/bigbt.preset | @/bigbt\.preset:3: bode_to must be .*'1e999'$
big-height     | - | plot bode --height 1e999 | --height must be a whole number .*got '1e999'$
big-from       | - | bode --from 1e999 | --from must be a frequency .*got '1e999'$
# nan
nan-set        | - | report -s amp_deg=nan | -s amp_deg=nan: amp_deg must be a finite number, got 'nan'$
nan-damping    | - | bode -s d_s=nan | -s d_s=nan: d_s must be a finite number, got 'nan'$
nan-mass       | - | report @/nanmo.preset | @/nanmo\.preset:2: m_o must be a finite number, got 'nan'$
nan-bodefrom   | - | batch @/nanbf.preset | @/nanbf\.preset:3: bode_from must be a frequency from 1e-06 to 1e\+06 Hz, got 'nan'$
nan-harmonic   | - | report @/nanh.preset | @/nanh\.preset:3: harmonics: .*'10/nan'
nan-from       | - | bode --from nan | --from must be a frequency .*got 'nan'$
# negative or zero where not allowed
neg-ds         | - | report -s d_s=-1 | -s d_s=-1: d_s must be >= 0 Nm s/rad, got -1$
neg-dp         | - | bode -s d_p=-0.1 | -s d_p=-0.1: d_p must be >= 0 Nm s/rad, got -0\.1$
neg-mo         | - | report -s m_o=-1 | -s m_o=-1: m_o must be >= 0 kg, got -1$
neg-g          | - | report -s g=-1 | -s g=-1: g must be >= 0 m/s\^2, got -1$
neg-l          | - | laws -s l=-1 | -s l=-1: l must be >= 0 m, got -1$
neg-ii         | - | report -s I_i=-1 | -s I_i=-1: I_i must be > 0 kg m\^2, got -1$
neg-freq       | - | report -s freq_hz=-1 | -s freq_hz=-1: freq_hz must be > 0 Hz, got -1$
zero-amp       | - | report -s amp_deg=0 | -s amp_deg=0: amp_deg must be > 0 deg, got 0$
neg-amp        | - | report -s amp_deg=-5 | -s amp_deg=-5: amp_deg must be > 0 deg, got -5$
neg-periods    | - | report -s periods=-1 | -s periods=-1: periods must be .*'-1'$
neg-kpo        | - | report -s k_po=-1 | -s k_po=-1: k_po must be >= 0 Nm/rad, got -1$
neg-kp         | - | map -s k_p=-1 --x freq_hz:1:2:2 | -s k_p=-1: k_p must be >= 0 Nm/rad, got -1$
neg-harmonic   | - | report -s trajectory=harmonics -s harmonics=-200/0 | harmonics: amplitude of entry 1 must be within \+-180 deg
neg-threads    | - | map --x k_s:1:2:2 --threads -1 | --threads must be a whole number .*got '-1'$
zero-width     | - | plot bode --width 0 | --width must be a whole number .*got '0'$
neg-height     | - | plot laws --height -1 | --height must be a whole number .*got '-1'$
neg-ds-preset  | - | report @/negds.preset | @/negds\.preset:2: d_s must be >= 0 Nm s/rad, got -1$
neg-ii-preset  | - | bode @/negii.preset | @/negii\.preset:2: I_i must be > 0 kg m\^2, got -1$
zero-freq-pre  | - | report @/zerof.preset | @/zerof\.preset:2: freq_hz must be > 0 Hz, got 0$
neg-amp-preset | - | report @/negamp.preset | @/negamp\.preset:2: amp_deg must be > 0 deg, got -5$
zero-periods   | - | report @/zeroper.preset | @/zeroper\.preset:2: periods must be .*
neg-kpo-preset | - | report @/negkpo.preset | @/negkpo\.preset:4: k_po must be >= 0 Nm/rad, got -0\.5$
zero-bodepts   | - | batch @/zeropts.preset | @/zeropts\.preset:3: bode_points must be a whole number .*got '0'$
neg-lawspts    | - | batch @/negpts.preset | @/negpts\.preset:3: laws_points must be a whole number .*got '-3'$
zero-bodefrom  | - | batch @/zerobf.preset | @/zerobf\.preset:3: bode_from must be a frequency from 1e-06 to 1e\+06 Hz, got '0'$
zero-mapn      | - | batch @/zeromx.preset | @/zeromx\.preset:3: .*map_x.*N must be a whole number >= 1, got '0'$
neg-mapks      | - | batch @/negmx.preset | @/negmx\.preset:3: .*map_x.*k_s must be > 0
mapz-no-mapy   | - | batch @/mapz.preset | @/mapz\.preset:4: .*map_z.*map_y
bode-from-to   | - | batch @/bft.preset | @/bft\.preset: .*bode_from must be below bode_to
# a name one slip away from a known one: "did you mean"
suggest-key    | - | report -s ks=100 | -s ks=100: unknown key 'ks' \(did you mean 'k_s'\?\)$
suggest-case   | - | bode -s K_PI=3 | -s K_PI=3: unknown key 'K_PI' \(did you mean 'k_pi'\?\)$
suggest-start  | - | laws -s amp=3 | -s amp=3: unknown key 'amp' \(did you mean 'amp_deg'\?\)$
suggest-ties   | - | report -s k_x=1 | unknown key 'k_x' \(did you mean 'k_s', 'k_p' or 'k_t'\?\)$
suggest-far    | - | report -s xyzzy=1 | -s xyzzy=1: unknown key 'xyzzy'$
suggest-pkey   | - | report @/typo.preset | @/typo\.preset:2: unknown key 'freq' \(did you mean 'freq_hz'\?\)$
suggest-pcase  | - | report @/typocase.preset | @/typocase\.preset:2: unknown key 'i_o' \(did you mean 'I_o'\?\)$
suggest-outkey | - | batch @/typoout.preset | @/typoout\.preset:3: unknown key 'bode_point' in \[output\] \(did you mean 'bode_points'\?\)$
suggest-output | - | batch @/typokind.preset | @/typokind\.preset:2: outputs: unknown output 'raport' .*\(did you mean 'report'\?\)$
suggest-pfmt   | - | batch @/typofmt.preset | @/typofmt\.preset:3: format must be tsv or csv, got 'cvs' \(did you mean 'csv'\?\)$
suggest-topo   | - | report -s topology=sae | topology must be .*, got 'sae' \(did you mean 'sea'\?\)$
suggest-traj   | - | report -s trajectory=harmonic | trajectory must be .*, got 'harmonic' \(did you mean 'harmonics'\?\)$
suggest-bool   | - | plot bode -s gravity=of | gravity must be on or off, got 'of' \(did you mean 'on' or 'off'\?\)$
suggest-cmd    | - | reprot -s k_s=1 | unknown command or option 'reprot' \(did you mean 'report'\?\)$
suggest-cmd1   | - | lwas | 'lwas' is neither a command nor a preset: .*\(did you mean 'laws'\?\)$
suggest-global | - | --tuor | unknown command or option '--tuor' \(did you mean '--tour'\?\)$
suggest-option | - | bode --fromm 1 | bode: unknown option '--fromm' \(did you mean '--from'\?\)$
suggest-optval | - | map --x k_s:1:2:2 --thread=2 | map: unknown option '--thread=2' \(did you mean '--threads'\?\)$
suggest-short  | - | report -q | report: unknown option '-q' \(see vsx report --help\)$
suggest-kind   | - | plot bod | plot: unknown picture 'bod' .*\(did you mean 'bode'\?\)$
suggest-grid   | - | map --x ks:1:2:2 | --x: grid: unknown key 'ks' \(did you mean 'k_s'\?\)$
suggest-plotkey| - | plot power --key kpi | --key must be .*, got 'kpi' \(did you mean 'k_pi'\?\)$
suggest-format | - | report --format cvs | --format must be tsv or csv, got 'cvs' \(did you mean 'csv'\?\)$
suggest-preset | - | report fig6-sea | fig6-sea: no such file, and no preset fig6-sea\.preset in .*presets \(did you mean 'fig6a-sea'\?\)$
# a preset name found nowhere: where vsx looked, for every command
name-report    | - | report nosuch | nosuch: no such file, and no preset nosuch\.preset in .*/vsx/presets, .*/presets or presets$
name-suffix    | - | bode nosuch.preset | nosuch\.preset: no such file, and no preset nosuch\.preset in
name-map       | - | map nosuch --x k_s:1:2:2 | nosuch: no such file, and no preset nosuch\.preset in
name-laws      | - | laws nosuch | nosuch: no such file, and no preset nosuch\.preset in
name-plot      | - | plot modes nosuch | nosuch: no such file, and no preset nosuch\.preset in
name-batch     | - | batch fig2a-sea nosuch | nosuch: no such file, and no preset nosuch\.preset in
name-two       | - | report fig2a-sea fig3-sopea | report: one preset only, got 'fig2a-sea' and 'fig3-sopea'$
name-tui       | - | nosuch | 'nosuch' is neither a command nor a preset: nosuch: no such file, and no preset nosuch\.preset in
# -s KEY=VALUE split by the shell at its blanks
split-eq       | - | report -s k_s = 100 | -s takes KEY=VALUE as one word, without spaces: -s k_s=100$
split-eq-value | - | report -s k_s= 100 | -s takes KEY=VALUE as one word, without spaces: -s k_s=100$
split-value-eq | - | report -s k_s =100 | -s takes KEY=VALUE as one word, without spaces: -s k_s=100$
split-no-eq    | - | bode -s k_s 100 | -s takes KEY=VALUE as one word, without spaces: -s k_s=100$
split-negative | - | laws -s k_s= -3 | -s takes KEY=VALUE as one word, without spaces: -s k_s=-3$
split-end      | - | report -s k_s = | -s takes KEY=VALUE as one word, without spaces: -s k_s=VALUE$
split-set      | - | map --set freq_hz = 2 --x k_s:1:2:2 | -s takes KEY=VALUE as one word, without spaces: -s freq_hz=2$
split-plot     | - | plot bode -s topology = pea | -s takes KEY=VALUE as one word, without spaces: -s topology=pea$
# a binary file, control characters
binary-bode    | - | bode @/binary.preset | @/binary\.preset:1: binary data
binary-batch   | - | batch @/binary.preset | @/binary\.preset:1: binary data
binary-plot    | - | plot modes @/binary.preset | @/binary\.preset:1: binary data
binary-tui     | - | @/binary.preset | @/binary\.preset:1: binary data
binary-png     | - | report @/png.preset | @/png\.preset:1: 
binary-csv     | - | report -s trajectory=file -s trajectory_file=@/binary.csv | @/binary\.csv
csv-nul        | - | report -s trajectory=file -s trajectory_file=@/nul.csv | @/nul\.csv:4: 
ctrl-value     | - | report @/esc.preset | @/esc\.preset:2: m_o must be a finite number
ctrl-cr        | - | report @/cr.preset | @/cr\.preset:3: expected KEY = VALUE
ctrl-key       | - | report @/esckey.preset | @/esckey\.preset:2: unknown key
ctrl-csv       | - | report -s trajectory=file -s trajectory_file=@/esc.csv | @/esc\.csv:3: not a number
ctrl-tui       | - | @/esc.preset | @/esc\.preset:2: m_o must be a finite number, got '\?\[2J\?\]0;vsx\?'$
# C1 controls, invalid UTF-8, escapes in a file name: one '?' each (one
# filter for every message); valid UTF-8 stays in a UTF-8 locale
c1-value       | utf8 | report @/c1.preset | @/c1\.preset:2: m_o must be a finite number, got '\?2J\?1m'$
c1-tui         | utf8 | @/c1.preset | @/c1\.preset:2: m_o must be a finite number, got '\?2J\?1m'$
c1-batch       | utf8 | batch @/c1.preset | @/c1\.preset:2: m_o must be a finite number, got '\?2J\?1m'$
c1-c-locale    | c | laws @/c1.preset | @/c1\.preset:2: m_o must be a finite number, got '\?2J\?1m'$
badutf8-value  | utf8 | report @/badutf8.preset | @/badutf8\.preset:2: m_o must be a finite number, got '1\?{6}x'$
badutf8-tui    | utf8 | @/badutf8.preset | @/badutf8\.preset:2: m_o must be a finite number, got '1\?{6}x'$
utf8-kept      | utf8 | report @/utf8.preset | @/utf8\.preset:2: m_o must be a finite number, got '1é→'$
utf8-c-locale  | c | report @/utf8.preset | @/utf8\.preset:2: m_o must be a finite number, got '1\?\?'$
name-esc       | - | report @/n\033[2J.preset | @/n\?\[2J\.preset:2: m_o must be a finite number, got 'x'$
name-esc-tui   | - | @/n\033[2J.preset | @/n\?\[2J\.preset:2: m_o must be a finite number, got 'x'$
name-osc-none  | - | bode @/no\033]0;x\007such.preset | @/no\?\]0;x\?such\.preset: No such file or directory$
name-c1-csv    | utf8 | report -s trajectory=file -s trajectory_file=@/q\0302\0233.csv | @/q\?\.csv: No such file or directory$
name-c1-raw    | utf8 | map @/x\0233.preset --x k_s:1:2:2 | @/x\?\.preset: No such file or directory$
# an empty file
empty-bode     | - | bode @/empty.preset | @/empty\.preset: empty preset
empty-map      | - | map @/empty.preset --x k_s:1:2:2 | @/empty\.preset: empty preset
empty-laws     | - | laws @/empty.preset | @/empty\.preset: empty preset
empty-batch    | - | batch @/empty.preset | @/empty\.preset: empty preset
empty-plot     | - | plot bode @/empty.preset | @/empty\.preset: empty preset
empty-tui      | - | @/empty.preset | @/empty\.preset: empty preset
empty-blank    | - | report @/blank.preset | @/blank\.preset: empty preset
empty-csv      | - | report -s trajectory=file -s trajectory_file=@/hdr.csv | @/hdr\.csv: 0 samples, at least [0-9]+ needed
# a directory given as preset or trajectory file
dir-bode       | - | bode @/dir.preset | @/dir\.preset: is a directory
dir-map        | - | map @/dir.preset --x k_s:1:2:2 | @/dir\.preset: is a directory
dir-laws       | - | laws @/dir.preset | @/dir\.preset: is a directory
dir-batch      | - | batch @/dir.preset | @/dir\.preset: is a directory
dir-plot       | - | plot map @/dir.preset | @/dir\.preset: is a directory
dir-tui        | - | @/dir.preset | @/dir\.preset: is a directory
dir-csv        | - | report -s trajectory=file -s trajectory_file=@/dir.csv | @/dir\.csv: is a directory, not a trajectory file$
dir-csv-preset | - | report @/dirp.preset | @/dir\.csv: is a directory, not a trajectory file$
dir-second     | - | batch @/onep.preset @/dir.preset | @/(one\.csv|dir\.preset)
# an unreadable file
locked-report  | nonroot | report @/locked.preset | @/locked\.preset: Permission denied$
locked-batch   | nonroot | batch @/locked.preset | @/locked\.preset: Permission denied$
locked-tui     | nonroot | @/locked.preset | @/locked\.preset: Permission denied$
locked-csv     | nonroot | report @/lockedp.preset | @/locked\.csv: Permission denied$
# a 10 MB line: over the size limit of a preset; 5000 characters: over the line limit
long-value     | - | report @/longval.preset | @/longval\.preset: [0-9]+ bytes, more than the 1024 KiB a preset may have$
long-comment   | - | bode @/longcom.preset | @/longcom\.preset: [0-9]+ bytes, more than the 1024 KiB
long-no-nl     | - | report @/longnonl.preset | @/longnonl\.preset: [0-9]+ bytes, more than the 1024 KiB
long-output    | - | batch @/longout.preset | @/longout\.preset: [0-9]+ bytes, more than the 1024 KiB
long-harmonics | - | map @/longh.preset --x k_s:1:2:2 | @/longh\.preset: [0-9]+ bytes, more than the 1024 KiB
line-value     | - | report @/lineval.preset | @/lineval\.preset:2: line longer than 4093 characters$
line-comment   | - | bode @/linecom.preset | @/linecom\.preset:2: line longer than 4093 characters$
line-no-nl     | - | report @/linenonl.preset | @/linenonl\.preset:2: line longer than 4093 characters$
line-harmonics | - | map @/lineh.preset --x k_s:1:2:2 | @/lineh\.preset:3: line longer than 4093 characters$
# files of hundreds of MB (sparse): refused from their size, not read
huge-preset    | - | report @/huge.preset | @/huge\.preset: 314572800 bytes, more than the 1024 KiB a preset may have$
huge-tui       | - | @/huge.preset | @/huge\.preset: 314572800 bytes, more than the 1024 KiB
huge-batch     | - | batch @/huge.preset | @/huge\.preset: 314572800 bytes
huge-csv       | - | report -s trajectory=file -s trajectory_file=@/huge.csv | @/huge\.csv: 314572800 bytes, more than the 64 MiB a trajectory file may have$
# a value longer than its reader takes is refused, never cut
long-outputs   | - | batch @/longlist.preset | @/longlist\.preset:3: outputs: list longer than 255 characters$
long-mapx      | - | batch @/longmapx.preset | @/longmapx\.preset:3: map_x: longer than 127 characters$
long-harmlist  | - | report @/longhl.preset | @/longhl\.preset:3: harmonics: list longer than 2047 characters$
long-csv       | - | report -s trajectory=file -s trajectory_file=@/long.csv | @/long\.csv:1: line longer than [0-9]+ characters$
long-csv-com   | - | report -s trajectory=file -s trajectory_file=@/long2.csv | @/long2\.csv:10: line longer than [0-9]+ characters$
long-csv-pre   | - | batch @/longp.preset | @/long\.csv:1: line longer than [0-9]+ characters$
# a trajectory file with one sample
one-report     | - | report -s trajectory=file -s trajectory_file=@/one.csv | @/one\.csv: 1 samples?, at least [0-9]+ needed
one-map        | - | map -s trajectory=file -s trajectory_file=@/one.csv --x k_s:1:2:2 | @/one\.csv: 1 samples?, at least [0-9]+ needed
one-plot       | - | plot power -s trajectory=file -s trajectory_file=@/one.csv | @/one\.csv: 1 samples?, at least [0-9]+ needed
one-timeval    | - | report -s trajectory=file -s trajectory_file=@/onetv.csv | @/onetv\.csv: 1 samples?, at least [0-9]+ needed
one-comments   | - | report -s trajectory=file -s trajectory_file=@/onecom.csv | @/onecom\.csv: 1 samples?, at least [0-9]+ needed
one-batch      | - | batch @/onep.preset | @/one\.csv: 1 samples?, at least [0-9]+ needed
# a trajectory file with non-numbers
csv-timeval    | - | report -s trajectory=file -s trajectory_file=@/tvjunk.csv | @/tvjunk\.csv:2: not a number: 'abc'$
csv-nan        | - | report -s trajectory=file -s trajectory_file=@/nan.csv | @/nan\.csv:3: not a number: 'nan'$
csv-inf        | - | report -s trajectory=file -s trajectory_file=@/inf.csv | @/inf\.csv:3: not a number: '-inf'$
csv-1e999      | - | report -s trajectory=file -s trajectory_file=@/big.csv | @/big\.csv:4: not a number: '1e999'$
csv-hex        | - | report -s trajectory=file -s trajectory_file=@/hex.csv | @/hex\.csv:3: not a number: '0x10'$
csv-junk       | - | map -s trajectory=file -s trajectory_file=@/junk.csv --x k_s:1:2:2 | @/junk\.csv:3: not a number: '3x'$
csv-semicolon  | - | plot spectrum -s trajectory=file -s trajectory_file=@/semi.csv | @/semi\.csv:4: not a number: '4x'$
csv-batch      | - | batch @/nanp.preset | @/nan\.csv:3: not a number: 'nan'$
csv-euro       | - | report -s trajectory=file -s trajectory_file=@/euro.csv | @/euro\.csv:1: not a number: '0,0' \(a decimal comma: vsx reads a decimal point\)$
csv-euro-one   | - | report -s trajectory=file -s trajectory_file=@/euro1.csv | @/euro1\.csv:6: time 9 s after 10 s: the time column must increase \(decimal commas\? vsx reads decimal points\)$
csv-3-fields   | - | report -s trajectory=file -s trajectory_file=@/three.csv | @/three\.csv:1: 3 fields; a line holds VALUE or TIME,VALUE$
csv-empty-fld  | - | report -s trajectory=file -s trajectory_file=@/emptyf.csv | @/emptyf\.csv:3: field 2 is empty$
csv-mixed-fld  | - | report -s trajectory=file -s trajectory_file=@/mixedf.csv | @/mixedf\.csv:3: 1 field, line 1 has 2$
csv-ramp       | - | report -s trajectory=file -s trajectory_file=@/ramp.csv | @/ramp\.csv: the ends do not join: the first sample is 0 deg, the last 9\.9 deg
csv-ramp-map   | - | map -s trajectory=file -s trajectory_file=@/ramp.csv --x k_s:1:2:2 | @/ramp\.csv: the ends do not join
csv-ramp-plot  | - | plot power -s trajectory=file -s trajectory_file=@/ramp.csv | @/ramp\.csv: the ends do not join
csv-time-gap   | - | report -s trajectory=file -s trajectory_file=@/gap.csv | @/gap\.csv:51: a time step of 0\.008 s where the steps are 0\.004 s
harm-empty     | - | report @/emptyh.preset | @/emptyh\.preset:3: harmonics: entry 2 is empty$
harm-empty-set | - | report -s trajectory=harmonics -s harmonics=10/0,5/0, | harmonics: entry 3 is empty$
harm-empty-1st | - | report -s trajectory=harmonics -s harmonics=,10/0 | harmonics: entry 1 is empty$
# the limits of a sweep are one table for presets and options
sweep-bodeto   | - | batch @/bt308.preset | @/bt308\.preset:3: bode_to must be a frequency from 1e-06 to 1e\+06 Hz, got '1e308'$
sweep-tiny     | - | bode --from 1e-303 --to 1e6 --points 4 | --from must be a frequency from 1e-06 to 1e\+06 Hz, got '1e-303'$
sweep-huge     | - | laws --to 1e308 | --to must be a frequency from 1e-06 to 1e\+06 Hz, got '1e308'$
# two presets that would write one file; one preset twice
batch-clash    | - | batch @/a/y.preset @/b/y.preset | batch: @/a/y\.preset and @/b/y\.preset would both write .*/y-report\.tsv
batch-twice    | - | batch @/a/y.preset @/a/y.preset | batch: @/a/y\.preset is given twice$
# optimize: its ranges, its metric, its band, the keys a topology lacks
opt-no-vary    | - | optimize | optimize: --vary KEY:FROM:TO is required$
opt-unknown    | - | optimize --vary k_x:1:2 | --vary: unknown key 'k_x' \(did you mean 'k_s'
opt-not-mapped | - | optimize --vary m_o:1:2 | --vary: m_o cannot be varied \(k_s, k_pi, k_po, k_p, freq_hz, amp_deg, gear_ratio can\)$
opt-from-to    | - | optimize --vary k_s:750:10 | --vary: k_s: FROM must be below TO, got 'k_s:750:10'$
opt-from-is-to | - | optimize --vary k_s:10:10 | --vary: k_s: FROM must be below TO, got 'k_s:10:10'$
opt-no-to      | - | optimize --vary k_s:10 | --vary: a range is KEY:FROM:TO, got 'k_s:10'$
opt-n-given    | - | optimize --vary k_s:10:750:5 | --vary: a range is KEY:FROM:TO, got 'k_s:10:750:5'$
opt-nan        | - | optimize --vary k_s:10:nan | --vary: k_s: FROM and TO must be finite numbers, got 'k_s:10:nan'$
opt-five       | - | optimize -s topology=siopea --vary k_s:1:2 --vary k_pi:1:2 --vary k_po:1:2 --vary freq_hz:1:2 --vary amp_deg:1:2 | --vary: at most 4 keys can be varied$
opt-twice      | - | optimize --vary k_s:10:20 --vary k_s:30:40 | optimize: --vary k_s varied twice$
opt-topology   | - | optimize --vary k_pi:10:750 | optimize: --vary k_pi has no effect on topology sea$
opt-pea-ks     | - | optimize -s topology=pea --vary k_s:10:750 | optimize: --vary k_s has no effect on topology pea$
opt-harm-amp   | - | optimize -s trajectory=harmonics -s harmonics=10/0 --vary amp_deg:1:20 | optimize: --vary amp_deg has no effect with trajectory = harmonics$
opt-range      | - | optimize --vary k_s:0:10 | optimize: --vary k_s must be > 0 Nm/rad, got 0$
opt-robust-0   | - | optimize --vary k_s:10:750 --robust 0 | --robust must be a positive number \(a percentage\), got '0'$
opt-robust-neg | - | optimize --vary k_s:10:750 --robust -5 | --robust must be a positive number \(a percentage\), got '-5'$
opt-robust-txt | - | optimize --vary k_s:10:750 --robust 5% | --robust must be a positive number \(a percentage\), got '5%'$
opt-robust-nil | - | optimize --vary k_s:10:750 --robust | --robust needs a value$
opt-metric     | - | optimize --vary k_s:10:750 --metric p_avg | --metric: unknown metric 'p_avg' \(did you mean 'p_avg_w'\?\)
opt-metrics    | - | optimize --vary k_s:10:750 --metric p_avg_w,p_elec_w | optimize: --metric takes one key, got 2$
opt-over-same  | - | optimize --vary k_s:10:750 --over k_s:10:20:3 | optimize: k_s is both varied and swept$
opt-over-n     | - | optimize --vary k_s:10:750 --over freq_hz:1:2 | --over: grid must be KEY:FROM:TO:N, got 'freq_hz:1:2'$
opt-over-topo  | - | optimize --vary k_s:10:750 --over k_p:10:20:3 | optimize: k_p has no effect on topology sea$
opt-over-range | - | optimize --vary k_s:10:750 --over freq_hz:0:2:3 | optimize: freq_hz must be > 0 Hz, got 0$
opt-option     | - | optimize --vary k_s:10:750 --vari k_s:1:2 | optimize: unknown option '--vari' \(did you mean '--vary'\?\)$
EOF

# --- running it --------------------------------------------------------------------------
ROOT=0
[ "$(id -u)" -eq 0 ] && ROOT=1
NSKIP=0
set -f
while IFS='|' read -r name flags cmd ere; do
	name=$(echo $name)
	case $name in '' | '#'*) continue ;; esac
	flags=$(echo $flags)
	if [ "$flags" = nonroot ] && [ $ROOT = 1 ]; then
		NSKIP=$((NSKIP + 1))
		continue
	fi
	loc=
	case $flags in utf8) loc=LC_ALL=C.UTF-8 ;; c) loc=LC_ALL=C ;; esac
	# the ERE: blanks around the field go, the rest is kept
	ere=$(printf '%s' "$ere" | sed -e 's/^ //' -e "s|@|$F|g")
	# shellcheck disable=SC2086
	set -- $(printf '%b' "$cmd" | sed "s|@|$F|g")
	out=
	case $1 in batch)
		out=$T/o-$name
		mkdir "$out"
		set -- "$@" -o "$out"
		;;
	esac
	env $loc "$VSX" "$@" </dev/null >"$T/out" 2>"$T/err"
	rc=$?
	NCHECK=$((NCHECK + 1))
	why=
	[ "$rc" -eq 2 ] || why="$why; exit status $rc, want 2"
	[ -s "$T/out" ] && why="$why; $(wc -c <"$T/out") bytes on stdout"
	nl=$(wc -l <"$T/err")
	[ "$nl" -eq 1 ] || why="$why; $nl lines on stderr, want 1"
	line=$(head -n 1 "$T/err")
	case $line in
	"vsx: "*)
		printf '%s\n' "${line#vsx: }" | grep -qE -- "$ere" ||
			why="$why; the message does not match /$(printf '%s' "$ere" | sed "s|$F|@|g")/"
		;;
	*) why="$why; the message does not start with 'vsx: '" ;;
	esac
	unsafe_bytes "$T/err" && why="$why; control characters or bytes that are not UTF-8 echoed on stderr"
	if [ -n "$out" ] && [ -n "$(ls -A "$out")" ]; then
		why="$why; batch wrote into its -o folder: $(ls -A "$out" | tr '\n' ' ')"
	fi
	[ -z "$why" ] ||
		fail "$name: vsx $(printf '%s' "$*" | LC_ALL=C tr -c '[:print:]' '?' | sed -e "s|$F|@|g" -e "s|$T|\$T|g")${why} (stderr: $(head -c 200 "$T/err" |
			tr '\n' ' ' | LC_ALL=C tr -c '[:print:]' '?' | sed "s|$F|@|g"))"
done <"$T/table"
set +f
chmod 644 "$F/locked.preset" "$F/locked.csv"
[ $NSKIP -eq 0 ] ||
	echo "badinput: skipped $NSKIP unreadable-file cases: running as root, who reads a chmod 000 file anyway"

finish
