# bash completion for vsx: commands, options, -s keys and their values,
# map axis and optimize --vary/--over keys, plot kinds and preset names. The words come from the
# program itself (vsx --complete ...), so they follow its tables.
# Installed by make install as share/bash-completion/completions/vsx.

# _vsx_args: COMP_WORDS with the words bash split at '=' and ':' joined
# again (KEY=VALUE, KEY:FROM:...), into _vsx_a; _vsx_n is the index of
# the word under the cursor
_vsx_args() {
	_vsx_a=()
	_vsx_n=-1
	local i w join=0
	for ((i = 0; i <= COMP_CWORD; i++)); do
		w=${COMP_WORDS[i]}
		if ((i > 0)) && [[ $w == [=:]* && $w != *[!=:]* || $join == 1 ]]; then
			_vsx_a[_vsx_n]+=$w
		else
			_vsx_a+=("$w")
			((_vsx_n++))
		fi
		join=0
		[[ $w == [=:]* && $w != *[!=:]* ]] && join=1
	done
}

# _vsx_reply PREFIX WORD...: the WORDs that start with PREFIX, each cut
# after the last '=' or ':' of PREFIX that is in COMP_WORDBREAKS (bash
# completes only what follows such a break character)
_vsx_reply() {
	local cur=$1 w cut= brk= wb=${COMP_WORDBREAKS-=:}
	shift
	[[ $wb == *=* ]] && brk+='='
	[[ $wb == *:* ]] && brk+=':'
	[[ -n $brk && $cur == *[$brk]* ]] && cut=${cur%[$brk]*}?
	for w in "$@"; do
		[[ $w == "$cur"* ]] && COMPREPLY+=("${w#$cut}")
	done
}

_vsx() {
	local vsx=${COMP_WORDS[0]} cur prev cmd pre= k
	[[ $vsx == */* || -n $(type -P "$vsx") ]] || vsx=vsx
	COMPREPLY=()
	_vsx_args
	cur=${_vsx_a[_vsx_n]}
	prev=
	((_vsx_n > 0)) && prev=${_vsx_a[_vsx_n - 1]}
	cmd=
	((_vsx_n > 1)) && cmd=${_vsx_a[1]}
	# --opt=VALUE as --opt VALUE
	if [[ $cur == --*=* ]]; then
		prev=${cur%%=*}
		pre=$prev=
		cur=${cur#*=}
	fi
	case $prev in
	-s | --set)
		if [[ $cur == *=* ]]; then
			k=${cur%%=*}
			if [[ $k == trajectory_file ]]; then
				compopt -o filenames 2>/dev/null
				_vsx_reply "$pre$cur" $(compgen -f -- "${cur#*=}" | sed "s|^|$pre$k=|")
			else
				_vsx_reply "$pre$cur" $("$vsx" --complete values "$k" 2>/dev/null | sed "s|^|$pre$k=|")
			fi
		else
			compopt -o nospace 2>/dev/null
			_vsx_reply "$pre$cur" $("$vsx" --complete keys 2>/dev/null | sed "s|^\(.*\)$|$pre\1=|")
		fi
		return 0
		;;
	--x | --y | --z | --axis | --vary | --over)
		if [[ $cur != *:* ]]; then
			compopt -o nospace 2>/dev/null
			_vsx_reply "$pre$cur" $("$vsx" --complete keys map 2>/dev/null | sed "s|^\(.*\)$|$pre\1:|")
		fi
		return 0
		;;
	--key)
		_vsx_reply "$pre$cur" $("$vsx" --complete stiffness 2>/dev/null | sed "s|^|$pre|")
		return 0
		;;
	--format)
		_vsx_reply "$pre$cur" $("$vsx" --complete formats "$cmd" 2>/dev/null | sed "s|^|$pre|")
		return 0
		;;
	--theme)
		_vsx_reply "$pre$cur" $("$vsx" --complete themes 2>/dev/null | sed "s|^|$pre|")
		return 0
		;;
	--metric)
		if [[ $cmd == plot ]]; then
			_vsx_reply "$pre$cur" $("$vsx" --complete metrics plot 2>/dev/null | sed "s|^|$pre|")
		else
			# map's list: the keys after the last comma
			local done=${cur%"${cur##*,}"}
			_vsx_reply "$cur" $("$vsx" --complete metrics 2>/dev/null | sed "s|^|$pre$done|")
		fi
		return 0
		;;
	-o | --output)
		compopt -o filenames 2>/dev/null
		COMPREPLY=($(compgen -d -- "$cur"))
		return 0
		;;
	--svg)
		compopt -o filenames 2>/dev/null
		COMPREPLY=($(compgen -f -- "$cur"))
		return 0
		;;
	--from | --to | --points | --threads | --width | --height | --robust | --shard)
		return 0
		;;
	esac
	if ((_vsx_n == 1)); then
		if [[ $cur == -* ]]; then
			_vsx_reply "$cur" $("$vsx" --complete options 2>/dev/null)
			return 0
		fi
		_vsx_reply "$cur" $("$vsx" --complete commands 2>/dev/null)
	elif [[ $cmd == plot && $_vsx_n == 2 ]]; then
		_vsx_reply "$cur" $("$vsx" --complete kinds 2>/dev/null)
		return 0
	elif [[ $cur == -* ]]; then
		_vsx_reply "$cur" $("$vsx" --complete options "$cmd" 2>/dev/null)
		return 0
	fi
	# a preset: by name on vsx's search path, or a file
	_vsx_reply "$cur" $("$vsx" --complete presets 2>/dev/null)
	compopt -o filenames 2>/dev/null
	COMPREPLY+=($(compgen -f -X '!*.preset' -- "$cur") $(compgen -d -- "$cur"))
	return 0
}
complete -F _vsx vsx
